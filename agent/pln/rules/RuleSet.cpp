#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

const std::vector<RuleStep>& standardRules() {
  static const std::vector<RuleStep> rules = {
      {"axiom (a stored fact)", byStoredFact},
      {"CrispUnificationRule (a quantified fact)", byCrispUnification},
      {"SimpleANDRule / SequentialANDRule", byConjunction},
      {"ModusPonensRule / RewritingRule (ground implications)", byModusPonens},
      {"CrispUnificationRule + ModusPonensRule (quantified implications)", byQuantifiedModusPonens},
      {"DeductionRule", byDeduction},
  };
  return rules;
}

}  // namespace fetchworld::agent::pln::rules
