#include "agent/control/AgentConfig.h"

#include <limits>
#include <ostream>
#include <variant>

#include "common/ConfigReader.h"

namespace fetchworld::agent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One value of a section: where it lives, and what it must be. Reading and
// printing go through the same table, so that a key is named once.
struct Field {
  const char* key;
  std::variant<double*, bool*, std::size_t*> value;
  double low = -kInf, high = kInf;  // a number's range (a whole number's, for counts)
  bool open_low = false;            // the low end excluded
  const char* expected = "";        // the error when out of range (counts: ConfigReader's)
};

struct Section {
  const char* name;
  std::vector<Field> fields;
};

std::vector<Section> sections(AgentConfig& c) {
  auto& p = c.planning;
  auto& v = c.variation;
  auto& x = c.expectation;
  auto& e = c.exploration;
  const char* kProbability = "expected a probability, from 0 to 1";
  return {
      {"planning",
       {{"period", &p.period},
        {"min_strength", &p.min_strength},
        {"weigh_evidence", &p.weigh_evidence},
        {"weak_premise", &p.weak_premise, 0, 1, false, "expected a strength, from 0 to 1"},
        {"evidence_prior", &p.evidence_prior, 0, kInf, false, "expected a number of at least 0"},
        {"max_steps", &p.max_steps, 1, 100000000},
        {"avoid_paths", &p.avoid_paths, 0, 100},
        {"instant_memory", &p.instant_memory, 0, kInf, false, "expected seconds, at least 0"},
        {"weak_plan_chance", &p.weak_plan_chance, 0, 1, false, kProbability}}},
      {"variation",
       {{"chance", &v.chance, 0, 1, false, kProbability},
        {"tries", &v.tries, 0, 1000},
        {"proofs", &v.proofs, 0, 1000},
        {"unplannable_wait", &v.unplannable_wait, 0, kInf, false, "expected seconds, at least 0"}}},
      {"expectation",
       {{"goal_wait", &x.goal_wait},
        {"disappointment_memory", &x.disappointment_memory},
        {"failure_memory", &x.failure_memory}}},
      {"exploration",
       {{"action_period", &e.action_period},
        {"salience", &e.salience},
        {"salience_memory", &e.salience_memory, 0, kInf, true, "expected seconds, more than 0"},
        {"novelty", &e.novelty, 0, 4, false, "expected a number from 0 to 4"}}},
      {"execution",
       {{"remedy_chance", &c.execution.remedy_chance, 0, 1, false, kProbability},
        {"step_timeout", &c.execution.step_timeout, 0, kInf, true,
         "expected seconds, more than 0"}}},
      {"kinds",
       {{"generalisation_prior", &c.kinds.generalisation_prior, 0, kInf, false,
         "expected a number of at least 0"},
        {"min_inheritance", &c.kinds.min_inheritance, 0, 1, false,
         "expected a degree, from 0 to 1"},
        {"max_bindings", &c.kinds.max_bindings, 1, 100000}}},
  };
}

void read(const ConfigReader& r, const Field& f) {
  if (auto* d = std::get_if<double*>(&f.value)) {
    const double value = r.number(f.key, **d);
    const bool low_ok = f.open_low ? value > f.low : value >= f.low;
    if (!(low_ok && value <= f.high)) r.fail(f.key, f.expected);
    **d = value;
  } else if (auto* b = std::get_if<bool*>(&f.value)) {
    **b = r.boolean(f.key, **b);
  } else {
    std::size_t* n = std::get<std::size_t*>(f.value);
    *n = static_cast<std::size_t>(r.whole(f.key, static_cast<std::int64_t>(*n),
                                          static_cast<std::int64_t>(f.low),
                                          static_cast<std::int64_t>(f.high)));
  }
}

std::string text(const Field& f) {
  if (auto* d = std::get_if<double*>(&f.value)) return nlohmann::json(**d).dump();
  if (auto* b = std::get_if<bool*>(&f.value)) return **b ? "true" : "false";
  return std::to_string(*std::get<std::size_t*>(f.value));
}

}  // namespace

AgentConfig AgentConfig::load(const std::string& path) {
  const nlohmann::json doc = ConfigReader::parseObject(ConfigReader::readFile(path), path);
  const ConfigReader r(doc, path);
  AgentConfig c;
  std::vector<std::string> known = {"comment", "prototypes", "predicates", "miner",      "axioms",
                                    "goal",    "avoid",      "actions",    "save_period"};
  for (const Section& s : sections(c)) known.emplace_back(s.name);
  r.allowOnly(known);
  const std::string dir = folderOf(path);
  c.source = path;
  c.body = Body::read(r, dir);
  c.miner = MinerOptions::load(resolvedIn(dir, r.string("miner")));
  c.axioms_path = resolvedIn(dir, r.string("axioms"));
  c.goal = r.string("goal");
  c.avoid = r.string("avoid", c.avoid);
  for (const Section& s : sections(c)) {
    const auto section = r.optionalChild(s.name);
    if (!section) continue;
    std::vector<std::string> keys;
    for (const Field& f : s.fields) keys.emplace_back(f.key);
    section->allowOnly(keys);
    for (const Field& f : s.fields) {
      read(*section, f);
      if (section->has(f.key)) c.stated.push_back(std::string(s.name) + "." + f.key);
    }
  }
  c.save_period = r.number("save_period", c.save_period);
  if (r.has("save_period")) c.stated.emplace_back("save_period");
  return c;
}

void AgentConfig::print(std::ostream& out) const {
  const auto from = [&](const std::string& key) {
    return std::find(stated.begin(), stated.end(), key) != stated.end() ? source
                                                                        : std::string("default");
  };
  out << "goal = " << goal << "  (" << source << ")\n";
  out << "avoid = " << (avoid.empty() ? "(nothing)" : avoid) << "  ("
      << (avoid.empty() ? "default" : source) << ")\n";
  out << "actions =";
  for (const auto& a : body.actions.all()) out << " " << a.name << " (" << a.command << ")";
  out << "  (" << source << ")\n";
  out << "prototypes, predicates, miner, axioms: files named by " << source
      << " (the miner's defaults: agent/mining/MinerOptions.h)\n";
  AgentConfig copy = *this;
  for (const Section& s : sections(copy)) {
    for (const Field& f : s.fields) {
      const std::string key = std::string(s.name) + "." + f.key;
      out << key << " = " << text(f) << "  (" << from(key) << ")\n";
    }
  }
  out << "save_period = " << nlohmann::json(save_period).dump() << "  (" << from("save_period")
      << ")\n";
}

}  // namespace fetchworld::agent
