#include "agent/control/AgentConfig.h"

#include "common/Commands.h"
#include "common/ConfigReader.h"

namespace fetchworld::agent {
namespace {
// The server's commands an agent can send from a perceived object or at random.
std::vector<std::string> agentCommands() {
  std::vector<std::string> out;
  for (const auto& c : commandTable()) {
    if (!c.teacher_only && makeCommand(c, Eigen::Vector3d::Zero(), 0)) out.emplace_back(c.name);
  }
  return out;
}
}  // namespace

AgentConfig AgentConfig::load(const std::string& path) {
  const nlohmann::json doc = ConfigReader::parseObject(ConfigReader::readFile(path), path);
  const ConfigReader r(doc, path);
  r.allowOnly({"comment", "prototypes", "predicates", "miner", "axioms", "goal", "avoid", "actions",
               "planning", "exploration", "save_period"});
  const std::string dir = path.find('/') == std::string::npos
                              ? std::string(".")
                              : path.substr(0, path.find_last_of('/'));
  auto file = [&](const std::string& key) {
    const std::string f = r.string(key);
    return f.empty() || f[0] == '/' ? f : dir + "/" + f;
  };
  AgentConfig c;
  c.prototypes = PrototypeSet::load(file("prototypes"));
  c.predicates = PredicateSet::load(file("predicates"));
  c.miner = MinerOptions::load(file("miner"));
  c.axioms_path = file("axioms");
  c.goal = r.string("goal", c.goal);
  c.avoid = r.string("avoid", c.avoid);
  for (const ConfigReader& a : r.array("actions")) {
    a.allowOnly({"name", "command", "argument"});
    ActionDefinition d;
    d.name = a.string("name");
    d.command = a.choice("command", agentCommands());
    const std::string arg = a.choice("argument", {"none", "object", "held"});
    d.argument = arg == "object" ? ActionDefinition::Argument::kObject
                 : arg == "held" ? ActionDefinition::Argument::kHeld
                                 : ActionDefinition::Argument::kNone;
    c.actions.push_back(std::move(d));
  }
  if (c.actions.empty()) r.fail("actions", "expected at least one action");
  if (auto p = r.optionalChild("planning")) {
    p->allowOnly({"period", "min_strength", "evidence_prior", "max_steps", "failure_memory",
                  "disappointment_memory", "goal_wait", "avoid_paths", "instant_memory",
                  "weak_premise", "weigh_evidence"});
    c.plan_period = p->number("period", c.plan_period);
    c.min_strength = p->number("min_strength", c.min_strength);
    c.weigh_evidence = p->boolean("weigh_evidence", c.weigh_evidence);
    c.weak_premise = p->number("weak_premise", c.weak_premise);
    if (!(c.weak_premise >= 0 && c.weak_premise <= 1)) {
      p->fail("weak_premise", "expected a strength, from 0 to 1");
    }
    c.evidence_prior = p->number("evidence_prior", c.evidence_prior);
    if (c.evidence_prior < 0) p->fail("evidence_prior", "expected a number of at least 0");
    c.max_steps = static_cast<std::size_t>(
        p->whole("max_steps", static_cast<std::int64_t>(c.max_steps), 1, 100000000));
    c.failure_memory = p->number("failure_memory", c.failure_memory);
    c.disappointment_memory = p->number("disappointment_memory", c.disappointment_memory);
    c.goal_wait = p->number("goal_wait", c.goal_wait);
    c.instant_memory = p->number("instant_memory", c.instant_memory);
    if (!(c.instant_memory >= 0)) p->fail("instant_memory", "expected seconds, at least 0");
    c.avoid_paths = static_cast<std::size_t>(
        p->whole("avoid_paths", static_cast<std::int64_t>(c.avoid_paths), 0, 100));
  }
  if (auto e = r.optionalChild("exploration")) {
    e->allowOnly({"action_period", "salience", "salience_memory", "weak_plan_chance",
                  "variation_chance", "variation_tries", "novelty", "remedy_chance"});
    c.action_period = e->number("action_period", c.action_period);
    c.salience = e->number("salience", c.salience);
    c.salience_memory = e->number("salience_memory", c.salience_memory);
    if (!(c.salience_memory > 0)) e->fail("salience_memory", "expected seconds, more than 0");
    c.weak_plan_chance = e->number("weak_plan_chance", c.weak_plan_chance);
    if (c.weak_plan_chance < 0 || c.weak_plan_chance > 1)
      e->fail("weak_plan_chance", "expected a probability, from 0 to 1");
    c.variation_chance = e->number("variation_chance", c.variation_chance);
    if (!(c.variation_chance >= 0 && c.variation_chance <= 1))
      e->fail("variation_chance", "expected a probability, from 0 to 1");
    c.variation_tries = static_cast<std::size_t>(
        e->whole("variation_tries", static_cast<std::int64_t>(c.variation_tries), 0, 1000));
    c.novelty = e->number("novelty", c.novelty);
    if (!(c.novelty >= 0 && c.novelty <= 4)) e->fail("novelty", "expected a number from 0 to 4");
    c.remedy_chance = e->number("remedy_chance", c.remedy_chance);
    if (!(c.remedy_chance >= 0 && c.remedy_chance <= 1))
      e->fail("remedy_chance", "expected a probability, from 0 to 1");
  }
  c.save_period = r.number("save_period", c.save_period);
  return c;
}

}  // namespace fetchworld::agent
