#include <stdexcept>

#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

const std::vector<RuleStep>& allRules() {
  static const std::vector<RuleStep> rules = {
      {"axiom", "axiom (a stored fact)", byStoredFact},
      {"crisp-unification", "CrispUnificationRule (a quantified fact)", byCrispUnification},
      {"conjunction", "SimpleANDRule / SequentialANDRule", byConjunction},
      {"modus-ponens", "ModusPonensRule / RewritingRule (ground implications)", byModusPonens},
      {"quantified-modus-ponens",
       "CrispUnificationRule + ModusPonensRule (quantified implications)", byQuantifiedModusPonens},
      {"deduction", "DeductionRule", byDeduction},
      {"inversion", "InversionRule", byInversion},
      {"induction", "InductionRule", byInduction},
      {"abduction", "AbductionRule", byAbduction},
      {"similarity", "InheritanceToSimilarityRule", bySimilarity},
      {"disjunction", "SimpleORRule", byDisjunction},
      {"negation", "NOTRule", byNegation},
      {"member-deduction", "MemberDeductionRule", byMemberDeduction},
      {"evaluation-implication", "EvaluationImplicationRule", byEvaluationImplication},
  };
  return rules;
}

const std::vector<RuleStep>& planningRules() {
  static const std::vector<RuleStep> rules = selectRules(
      "axiom,crisp-unification,conjunction,modus-ponens,quantified-modus-ponens,deduction");
  return rules;
}

std::vector<RuleStep> selectRules(std::string_view spec) {
  std::vector<bool> chosen(allRules().size(), false);
  std::size_t from = 0;
  while (from <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', from), spec.size());
    const std::string_view id = spec.substr(from, comma - from);
    from = comma + 1;
    if (id == "all") {
      chosen.assign(chosen.size(), true);
      continue;
    }
    if (id == "planning") {
      for (const RuleStep& r : planningRules()) {
        for (std::size_t i = 0; i < chosen.size(); ++i) {
          if (allRules()[i].apply == r.apply) chosen[i] = true;
        }
      }
      continue;
    }
    bool known = false;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      if (allRules()[i].id == id) chosen[i] = known = true;
    }
    if (!known) {
      throw std::invalid_argument("unknown rule '" + std::string(id) +
                                  "' (the rules: all, planning, " + ruleIds(allRules()) + ")");
    }
  }
  std::vector<RuleStep> rules;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    if (chosen[i]) rules.push_back(allRules()[i]);
  }
  return rules;
}

std::string ruleIds(const std::vector<RuleStep>& rules) {
  std::string ids;
  for (const RuleStep& r : rules) ids += (ids.empty() ? "" : ", ") + std::string(r.id);
  return ids;
}

}  // namespace fetchworld::agent::pln::rules
