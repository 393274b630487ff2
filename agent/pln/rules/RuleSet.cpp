#include <stdexcept>

#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

// Each rule's step, defined in the rule's own file.
// A stored fact is an axiom (a plan's target itself must be derived, or nothing would be planned).
void byStoredFact(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// CrispUnification with a quantified fact, e.g. (EvaluationLink try $X).
void byCrispUnification(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// SimpleAND over the conjuncts; a SequentialAnd's earlier states discounted
// by what the later conjuncts' tries keep (SequentialANDRule).
void byConjunction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// Modus ponens (or rewriting, through a crisp implication) through the ground
// implications to the goal, as each applies now (the ExceptionRule), the most
// promising first (branch and bound).
void byModusPonens(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// ...and through quantified implications, instantiated by CrispUnification.
void byQuantifiedModusPonens(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// Deduction over implications and over inheritance (ball-1 -> ball -> toy) alike.
void byDeduction(BackwardChainer& chainer, const Goal& goal, Candidate& best);

// InversionRule: Inh/Imp(A, B) from Inh/Imp(B, A), stored or derived.
void byInversion(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// InductionRule: A->C from the stored B->A and B->C (B->A inverted, then deduction).
void byInduction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// AbductionRule: A->C from the stored A->B and C->B (C->B inverted, then deduction).
void byAbduction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// InheritanceToSimilarityRule: Sim(A, B) from Inh(A, B) and Inh(B, A).
void bySimilarity(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// SimpleORRule: Or(A, B, ...) from its disjuncts.
void byDisjunction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// NOTRule: Not(A) from A, and A from a known Not(A).
void byNegation(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// MemberDeductionRule: Member(x, C) from a stored Member(x, B) and Inh(B, C).
void byMemberDeduction(BackwardChainer& chainer, const Goal& goal, Candidate& best);
// EvaluationImplicationRule: Evaluation(Q, x) from a stored Evaluation(P, x) and Imp(P, Q).
void byEvaluationImplication(BackwardChainer& chainer, const Goal& goal, Candidate& best);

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
