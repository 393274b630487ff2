#pragma once
// Knowledge about kinds, drawn from knowledge about instances, and applied
// back to instances never seen before (transfer).
//
// An instance is a node with an InheritanceLink to a kind (ball-1 to ball):
// perception writes those. Each instance implication, e.g.
//   PredImp(SeqAnd(holding ball-1, near(me, person-1), try drop ball-1), Reward),
// is generalised by putting a variable in place of each instance, one per
// instance, typed by its kind:
//   PredImp(SeqAnd(holding $ball, near(me, $person), try drop $ball), Reward)
//   for $ball a ball and $person a person,
// whose truth value pools the evidence of all the instance implications of
// that form (Formulas.h: generalisation). Its own trials count too: when an
// application of it is followed and disappoints, that is a failure of the
// kind-level implication, and of that application (so that, of a can and a
// stick that both resemble a ball, the other is tried next).
//
// Applied to the instances at hand, each variable bound to a distinct
// instance of the variable's kind or, where there is none, of any kind that
// inherits from it intensionally (by the kinds' properties:
// InheritanceLink(ball, round)) at least min_inheritance, the kind-level truth value
// is discounted by that inheritance (Formulas.h: kindInstantiation) and put
// in the planner's Overlay, for ground implications that have no evidence of
// their own: what is known of an instance itself is never overridden by what
// is known of its kind. (Kind-level knowledge written in OpenCog's form,
// ImplicationScopeLink, is read too, and revised with what was derived: see
// scopedAtomese.) Nor is it applied, where instances of one kind at
// hand are known to lead to different outcomes (a red ball rewarded, a blue
// one punished), to those instances: the world tells them apart, and the
// absence of an implication about one of them is experience, not ignorance.
// Nor, where an instance it was learned from is at hand, to an instance there
// that looks different from it (a blue ball beside the red one punished): the
// difference is what would matter. Elsewhere it applies to any instance.
// The chainer shows such an implication as derived,
// GeneralisationRule from the instances, then KindInstantiationRule.
//
// The kind-level implications live here, not in the AtomSpace: they are
// re-derived from the instance implications (which are saved), so that there
// is one source of truth, and a quantified implication in the AtomSpace would
// be matched by the chainer without regard to kinds.

#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/pln/Overlay.h"

namespace fetchworld::agent::pln {

struct AbstractionParameters {
  double generalisation_prior = 1.0;  // the instance-count discount (Formulas.h: generalisation)
  // An instance of a kind inheriting less than this from a variable's kind is
  // not bound to it: too little is shared for the evidence to say anything.
  double min_inheritance = 0.3;
  // Bindings tried per kind-level implication, at most (the instances at
  // hand can make many).
  std::size_t max_bindings = 32;
};

struct KindImplication {
  Handle atom;                    // the implication with VariableNodes (in the AtomSpace, no TV)
  std::vector<Handle> variables;  // in order of first appearance
  std::vector<Handle> kinds;      // of each variable
  std::vector<Handle> instances;  // the instance implications of this form
  // For each variable, the instance nodes it stands for in those (none for
  // knowledge stated in OpenCog's form).
  std::vector<std::vector<Handle>> sources;
  TruthValue tv;        // generalised from them, less its own failures
  double failures = 0;  // applications followed that disappointed
};

class KindAbstraction {
 public:
  // `kinds`: the kind nodes' names (a node inheriting from one is an instance).
  // One KindAbstraction serves one AtomSpace: what it derives is kept by Handle.
  explicit KindAbstraction(std::vector<std::string> kinds, AbstractionParameters parameters = {});

  // Re-derives the kind-level implications from the instance implications
  // with a truth value now in `space`.
  void update(AtomSpace& space);
  const std::vector<KindImplication>& implications() const { return implications_; }

  // Puts into `context` the kind-level implications applied to `instances`
  // (the instance nodes at hand), each ground implication with no evidence
  // of its own in `space`; `outcomes` (the goal, what is to be avoided) are
  // what instances of one kind are told apart by (see the top). `looks_alike`
  // (if set) says whether two instances look the same: where an instance the
  // knowledge came from is at hand, it is not carried to one there that
  // looks different (of a red ball punished, not to the blue ball beside it;
  // to a red or blue ball in another room, yes). Returns how many. What is
  // known, of kinds and of instances, is as of the latest update().
  using LooksAlike = std::function<bool(Handle, Handle)>;
  std::size_t instantiate(AtomSpace& space, const std::vector<Handle>& instances,
                          const std::vector<Handle>& outcomes, Overlay& context,
                          const LooksAlike& looks_alike = {});
  // Leaves out of `context` the tried actions, (EvaluationLink try X), on the
  // instances known (from a loaded AtomSpace) that are not at hand. Returns how many.
  std::size_t leaveOutAbsent(const AtomSpace& space, const std::vector<Handle>& at_hand,
                             const std::string& action_predicate, Overlay& context) const;
  // The kind-level implication `ground` was last instantiated from, if any.
  const KindImplication* sourceOf(Handle ground) const;
  // An application of a kind-level implication was followed, and its consequent did not come.
  void disappointed(Handle ground);

  // A kind-level implication in OpenCog's form:
  //   (PredictiveImplicationScopeLink (stv s c)
  //     (VariableList (TypedVariableLink (VariableNode "$ball") (TypeNode "ConceptNode")) ...)
  //     (TimeNode "0")
  //     (AndLink (InheritanceLink (VariableNode "$ball") (ConceptNode "ball")) ... P)
  //     Q)
  // (ImplicationScopeLink, without the lag, for an ImplicationLink). The lag is
  // written 0 and not read: a PredictiveImplication here weighs the wait
  // (TemporalFormulas.h) rather than naming one. update() reads this form back
  // from the AtomSpace, as knowledge stated by whoever wrote it.
  static std::string scopedAtomese(const AtomSpace& space, const KindImplication& k);

  // The kind of an instance node: its latest InheritanceLink to a kind; none when it has none.
  Handle kindOf(const AtomSpace& space, Handle instance) const;
  // How much of kind b's properties kind a has (Formulas.h: intensionalInheritance).
  double inheritance(const AtomSpace& space, Handle a, Handle b) const;

 private:
  struct Form {
    Handle atom;  // none when the implication names no instance
    std::vector<Handle> variables, kinds;
    std::vector<Handle> values;  // the instance each variable stands for
  };
  const Form& formOf(AtomSpace& space, Handle implication);
  bool isKind(const AtomSpace& space, Handle h) const;
  // `scope` as a kind-level implication: false when it is not one (a variable
  // without an InheritanceLink to a kind in P, or typed otherwise than ConceptNode).
  bool readScoped(AtomSpace& space, Handle scope, KindImplication& out) const;
  // The nodes in `link`, at any depth (an atom never changes: found once).
  const std::vector<Handle>& nodesOf(const AtomSpace& space, Handle link);
  // consequents_of_ for the instance implications of the latest update.
  void indexConsequents(const AtomSpace& space);
  // Its own failures into each kind-level implication's truth value.
  void applyFailures();

  std::unordered_set<std::string> kinds_;
  AbstractionParameters parameters_;
  std::unordered_map<Handle, Form> forms_;  // of instance implications, by implication
  std::vector<Handle> instances_;           // the instance implications of the latest update
  // The implications without variables (PredictiveImplications, then
  // Implications), and how far into each type's atoms they were read.
  std::vector<Handle> ground_[2];
  std::size_t ground_read_[2] = {0, 0};
  std::unordered_map<Handle, std::vector<Handle>> nodes_of_;  // nodesOf, by link
  // By node, the consequents of the instance implications it is in (what it is known to lead to).
  std::unordered_map<Handle, std::vector<Handle>> consequents_of_;
  std::unordered_set<Handle> indexed_;  // the instance implications read into consequents_of_
  std::vector<KindImplication> implications_;
  std::unordered_map<Handle, std::size_t> by_atom_;       // kind-level atom -> index
  std::unordered_map<Handle, double> failures_;           // by kind-level atom, kept across updates
  std::unordered_map<Handle, Handle> instantiated_from_;  // ground -> kind-level atom
  std::unordered_map<Handle, double> ground_failures_;    // by application
  // (kind-level atom, instances...) -> ground
  std::unordered_map<std::vector<Handle>, Handle, HandleSequenceHash> grounds_;
};

}  // namespace fetchworld::agent::pln
