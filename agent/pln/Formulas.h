#pragma once
// PLN truth-value formulas, each beside its name (after Goertzel, Ikle,
// Goertzel and Heljakka, "Probabilistic Logic Networks", Springer 2008, and
// OpenCog's implementations in opencog/pln). Where the two lineages differ the
// choice is stated at the function.

#include <optional>
#include <span>
#include <string>

#include "agent/atoms/TruthValue.h"

namespace fetchworld::agent::pln {

struct RuleParameters {
  // P(B | not A) in modus ponens when nothing better is known (current PLN: 0.2).
  double modus_ponens_default = 0.2;
  // Deduction's confidence discount (current PLN: 0.9).
  double deduction_confidence_factor = 0.9;
  // An implication at least this confident with strength 1 is crisp: the
  // Rewriting rule passes truth values through it unchanged.
  double crisp_confidence = 0.99;
  // Fraction of the smaller evidence count assumed shared by two revised
  // estimates (the atomspace merge uses 0.2; 0 for disjoint evidence).
  double revision_overlap = 0.0;
  // P(A) of an atom with no truth value, where a rule needs one (deduction,
  // inversion). OpenCog gives such atoms (1, 0), which fails deduction's
  // consistency conditions; this project takes 0.2, the same uninformed guess
  // as modus ponens' P(B | not A).
  double default_term_probability = 0.2;
};

// Implication A B, A |- B. Current PLN's form: sB = sAB sA + d (1 - sA),
// cB = min(cAB, cA). (The 2008 C++ form used the node probability of B for d.)
TruthValue modusPonens(const TruthValue& implication, const TruthValue& antecedent,
                       double default_strength);

// Whether P(B|A) = sAB is possible given P(A) = sA and P(B) = sB:
// 0 < sA and max((sA + sB - 1) / sA, 0) <= sAB <= min(sB / sA, 1).
bool consistentConditional(double sA, double sB, double sAB);

// Independence-based deduction A->B, B->C |- A->C, from the node
// probabilities sA, sB, sC. Nothing when the premises are inconsistent:
//   sAC = sAB sBC + (1 - sAB) (sC - sB sBC) / (1 - sB), or sC when sB > 0.99;
//   cAC = factor * min(cAB, cBC).
std::optional<TruthValue> deduction(const TruthValue& ab, const TruthValue& bc, double sA,
                                    double sB, double sC, double confidence_factor);

// Inversion (Bayes' rule), A->B |- B->A: sBA = sAB sA / sB, cBA = factor *
// cAB (OpenCog's takes min(cA, cB, cAB); term probabilities here are often
// the default, which has no confidence, so the rule's own discount stands in,
// as in deduction). Nothing when A->B is inconsistent with sA and sB.
std::optional<TruthValue> inversion(const TruthValue& ab, double sA, double sB,
                                    double confidence_factor);

// Similarity from the two inheritances, Inh(A, B), Inh(B, A) |- Sim(A, B):
// |A & B| / |A or B| = 1 / (1/sAB + 1/sBA - 1) (0 when either is 0),
// c = min(cAB, cBA).
TruthValue similarityFromInheritance(const TruthValue& ab, const TruthValue& ba);

// OR of independent disjuncts: s = 1 - prod(1 - s_i), c = min c_i.
TruthValue disjunction(std::span<const TruthValue> disjuncts);

// NOT: s = 1 - s, the same confidence.
TruthValue negation(const TruthValue& tv);

// SimpleAND: each conjunct on its own, assumed independent: s = product,
// c = min. Used for AndLink, SequentialAndLink and SimultaneousAndLink alike
// (the temporal order is carried by the link type, not by the number).
TruthValue simpleAnd(std::span<const TruthValue> conjuncts);

// Revision of two estimates of one atom: n = n1 + n2 - overlap min(n1, n2),
// s = (n1 s1 + n2 s2) / (n1 + n2). Two unknowns stay unknown.
TruthValue revision(const TruthValue& a, const TruthValue& b, double overlap = 0.0);
// `tv` revised with `failures` more observations in which it did not hold.
TruthValue withFailures(const TruthValue& tv, double failures);

// PredImp(A, C) from PredImp(A, C) and PredImp(A & B, C) when B does not
// hold: the evidence of the first that the second does not cover (the cases
// of A without B). Unknown when the second covers all of it.
TruthValue remainder(const TruthValue& general, const TruthValue& specific);

// A strength discounted for thin evidence, as if `prior` failures had been
// seen too: s n / (n + prior), n the truth value's count. Proofs are ranked
// by it, and what is to be avoided must reach min_strength by it.
double evidenceWeighted(const TruthValue& tv, double prior);

// Generalisation over instances (OpenCog's implication-scope direct
// evaluation, PLN's ImplicationScope from its instances): the kind-level
// implication's strength is the instances' pooled frequency,
// s = sum(n_i s_i) / sum(n_i), and its count their pooled count discounted
// for generalising from few instances, n = sum(n_i) m / (m + prior), with m
// the number of distinct instances: one ball is weak evidence about all balls,
// so that a kind-level implication never outranks its own instances. (The
// discount is this project's choice; PLN leaves the instance count open.)
TruthValue generalisation(std::span<const TruthValue> instances, double prior);

// Intensional inheritance of kinds by their properties (PLN book, ch. 12):
// how much of kind B's properties kind A has, |props(A) & props(B)| /
// |props(B)|; 1 for the same kind, 0 when B has no properties.
double intensionalInheritance(std::span<const std::string> a, std::span<const std::string> b);

// A kind-level implication applied to an instance whose kind inherits from
// the variable's kind to degree w (CrispUnification when w = 1): as deduction
// through Inheritance(instance's kind, variable's kind) <w> with nothing known
// of the consequent without the inheritance (taken as 0, the cautious end),
// s = w s_kind, and the count scaled by w: evidence about balls counts fully
// for a new ball and partly for a stick.
TruthValue kindInstantiation(const TruthValue& kind_level, double w);

// Rewriting: AND then modus ponens through a crisp implication; the truth
// value passes through unchanged.
inline TruthValue rewriting(const TruthValue& premise) {
  return premise;
}

// CrispUnification: binding variables of a quantified atom keeps its truth value.
inline TruthValue crispUnification(const TruthValue& quantified) {
  return quantified;
}

}  // namespace fetchworld::agent::pln
