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
  std::string agent = r.string("agent");
  if (!agent.empty() && agent[0] != '/' && path.find('/') != std::string::npos) {
    agent = path.substr(0, path.find_last_of('/')) + "/" + agent;
  }
  try {
    c.agent = AgentConfig::load(agent);
  } catch (const ConfigError& e) {
    r.fail("agent", e.what());  // which file named the broken one
  }
  auto seconds = [](const ConfigReader& reader, const std::string& key) {
    const double v = reader.number(key);
    if (!(v >= 0 && v <= 1e6)) reader.fail(key, "expected seconds, from 0 to 1e6");
    return v;
  };
  c.decision_period = seconds(r, "decision_period");
  c.action_timeout = seconds(r, "action_timeout");
  c.word_memory = seconds(r, "word_memory");
  if (c.learner == Learner::kQLearning) {
    const ConfigReader q = r.child("q_learning");
    q.allowOnly({"alpha", "gamma", "epsilon", "initial_value"});
    auto unit = [&](const std::string& key) {
      const double v = q.number(key);
      if (!(v >= 0 && v <= 1)) q.fail(key, "expected a number from 0 to 1");
      return v;
    };
    c.q_learning.alpha = unit("alpha");
    if (c.q_learning.alpha == 0) q.fail("alpha", "expected a learning rate above 0");
    c.q_learning.gamma = unit("gamma");
    c.q_learning.epsilon = unit("epsilon");
    c.q_learning.initial_value = q.number("initial_value");
    if (!(c.q_learning.initial_value >= -1e6 && c.q_learning.initial_value <= 1e6)) {
      q.fail("initial_value", "expected a number from -1e6 to 1e6");
    }
  }
  return c;
}

}  // namespace fetchworld::agent
