#include "agent/baselines/BaselineConfig.h"

#include "common/ConfigReader.h"

namespace fetchworld::agent {

BaselineConfig BaselineConfig::load(const std::string& path) {
  const nlohmann::json doc = ConfigReader::parseObject(ConfigReader::readFile(path), path);
  const ConfigReader r(doc, path);
  BaselineConfig c;
  const std::string learner = r.choice("learner", {"q-learning", "random"});
  c.learner = learner == "q-learning" ? Learner::kQLearning : Learner::kRandom;
  std::vector<std::string> known = {"comment",         "learner",        "agent",
                                    "decision_period", "action_timeout", "word_memory"};
  if (c.learner == Learner::kQLearning) known.emplace_back("q_learning");
  r.allowOnly(known);
  const std::string agent = resolvedIn(folderOf(path), r.string("agent"));
  try {
    c.agent = Body::load(agent);
  } catch (const ConfigError& e) {
    r.fail("agent", e.what());  // which file named the broken one
  }
  auto seconds = [&](const std::string& key, double fallback) {
    const double v = r.number(key, fallback);
    if (!(v >= 0 && v <= 1e6)) r.fail(key, "expected seconds, from 0 to 1e6");
    return v;
  };
  c.decision_period = seconds("decision_period", c.decision_period);
  c.action_timeout = seconds("action_timeout", c.action_timeout);
  c.word_memory = seconds("word_memory", c.word_memory);
  if (c.learner != Learner::kQLearning) return c;
  const auto q = r.optionalChild("q_learning");
  if (!q) return c;
  q->allowOnly({"alpha", "gamma", "epsilon", "initial_value"});
  QLearnerOptions& o = c.q_learning;
  auto unit = [&](const std::string& key, double fallback) {
    const double v = q->number(key, fallback);
    if (!(v >= 0 && v <= 1)) q->fail(key, "expected a number from 0 to 1");
    return v;
  };
  o.alpha = unit("alpha", o.alpha);
  if (o.alpha == 0) q->fail("alpha", "expected a learning rate above 0");
  o.gamma = unit("gamma", o.gamma);
  o.epsilon = unit("epsilon", o.epsilon);
  o.initial_value = q->number("initial_value", o.initial_value);
  if (!(o.initial_value >= -1e6 && o.initial_value <= 1e6)) {
    q->fail("initial_value", "expected a number from -1e6 to 1e6");
  }
  return c;
}

}  // namespace fetchworld::agent
