#include "agent/mining/MinerOptions.h"

#include <algorithm>

#include "common/ConfigReader.h"

namespace fetchworld::agent {
namespace {

bool among(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Fails `key` unless each of `names` is one of `listed` (the `what`).
void requireListed(const ConfigReader& r, const std::string& key,
                   const std::vector<std::string>& names, const std::vector<std::string>& listed,
                   const std::string& what) {
  for (const auto& n : names) {
    if (!among(listed, n)) r.fail(key, "'" + n + "' is not one of the " + what);
  }
}

// `key`: {antecedent: [targets]} (context_for, onset_for).
std::map<std::string, std::vector<std::string>> targetsOf(const ConfigReader& r,
                                                          const std::string& key,
                                                          const MinerOptions& o) {
  std::map<std::string, std::vector<std::string>> out;
  if (!r.has(key)) return out;
  const auto& m = r.json().at(key);
  const char* expected = "expected an object of antecedent: [targets]";
  if (!m.is_object()) r.fail(key, expected);
  for (const auto& [antecedent, targets] : m.items()) {
    if (!o.antecedents.empty()) requireListed(r, key, {antecedent}, o.antecedents, "antecedents");
    if (!targets.is_array()) r.fail(key, expected);
    auto& list = out[antecedent];
    for (const auto& t : targets) {
      if (!t.is_string()) r.fail(key, expected);
      list.push_back(t.get<std::string>());
    }
    requireListed(r, key, list, o.targets, "targets");
  }
  return out;
}

}  // namespace

MinerOptions MinerOptions::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  r.allowOnly({"comment",
               "targets",
               "antecedents",
               "actions",
               "single_case_targets",
               "action_targets",
               "context_for",
               "onset_for",
               "context_gap",
               "k",
               "lookback",
               "max_gap",
               "max_length",
               "max_recent",
               "min_weight",
               "min_count",
               "min_gain",
               "min_z",
               "min_lift",
               "simultaneity",
               "base_sample_period",
               "max_patterns",
               "min_improvement",
               "max_precondition_share",
               "evidence_half_life",
               "latency"});
  MinerOptions o;
  auto names = [&](const std::string& key) {
    std::vector<std::string> out;
    if (!r.has(key)) return out;
    const auto& v = r.json().at(key);
    if (!v.is_array()) r.fail(key, "expected an array of predicate names");
    for (const auto& n : v) {
      if (!n.is_string()) r.fail(key, "expected an array of predicate names");
      out.push_back(n.get<std::string>());
    }
    return out;
  };
  o.targets = names("targets");
  if (o.targets.empty()) r.fail("targets", "expected at least one target predicate");
  o.antecedents = names("antecedents");
  o.actions = names("actions");
  if (o.actions.empty()) {
    r.fail("actions", "expected the predicate(s) of the agent's own actions, e.g. [\"try\"]");
  }
  o.single_case_targets = names("single_case_targets");
  requireListed(r, "single_case_targets", o.single_case_targets, o.targets, "targets");
  o.action_targets = names("action_targets");
  requireListed(r, "action_targets", o.action_targets, o.targets, "targets");
  o.context_for = targetsOf(r, "context_for", o);
  o.onset_for = targetsOf(r, "onset_for", o);
  for (const auto& [antecedent, targets] : o.onset_for) {
    if (o.context_for.count(antecedent)) {
      r.fail("onset_for", "'" + antecedent + "' is in context_for too: it is one or the other");
    }
  }
  auto positive = [&](const std::string& key, double fallback) {
    const double v = r.number(key, fallback);
    if (!(v > 0)) r.fail(key, "expected a positive number");
    return v;
  };
  o.k = positive("k", o.k);
  o.context_gap = positive("context_gap", o.context_gap);
  o.lookback = positive("lookback", o.lookback);
  o.max_gap = positive("max_gap", o.max_gap);
  o.max_length = static_cast<int>(r.whole("max_length", o.max_length, 1, 4));
  o.max_recent = static_cast<int>(r.whole("max_recent", o.max_recent, 1, 10));
  o.min_weight = positive("min_weight", o.min_weight);
  if (o.min_weight >= 1) r.fail("min_weight", "expected a number below 1");
  o.min_count = static_cast<int>(r.whole("min_count", o.min_count, 1, 1000000));
  o.min_gain = r.number("min_gain", o.min_gain);
  o.min_z = r.number("min_z", o.min_z);
  o.min_lift = r.number("min_lift", o.min_lift);
  o.min_improvement = r.number("min_improvement", o.min_improvement);
  o.max_precondition_share = positive("max_precondition_share", o.max_precondition_share);
  o.evidence_half_life = r.number("evidence_half_life", o.evidence_half_life);
  o.latency = r.number("latency", o.latency);
  if (o.latency < 0) r.fail("latency", "expected a number of at least 0");
  o.simultaneity = positive("simultaneity", o.simultaneity);
  o.base_sample_period = positive("base_sample_period", o.base_sample_period);
  o.max_patterns = static_cast<std::size_t>(
      r.whole("max_patterns", static_cast<std::int64_t>(o.max_patterns), 1, 10000000));
  return o;
}

MinerOptions MinerOptions::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

}  // namespace fetchworld::agent
