#include "agent/pln/BackwardChainer.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include "agent/pln/Schematizer.h"
#include "agent/pln/Unifier.h"

namespace fetchworld::agent::pln {

BackwardChainer::BackwardChainer(AtomSpace& space, ChainerOptions options, ImplicationIndex* index)
    : space_(space), options_(std::move(options)), index_(index) {
  if (!index_) index_ = &own_index_.emplace(space_);
  assert(&index_->space() == &space_);
}

void BackwardChainer::collectQuantified() {
  quantified_facts_.clear();
  quantified_implications_.clear();
  // (What holds now, the Overlay's facts, is ground: only the space's are quantified.)
  for (Handle h : space_.withVariablesValued()) {
    const AtomType type = space_.type(h);
    if (type == AtomType::kVariableNode || tvOf(h).isUnknown()) continue;
    if (isImplication(type) && space_.hasVariables(space_.outgoing(h, 1))) {
      quantified_implications_.push_back(h);
    } else if (!isImplication(type)) {
      quantified_facts_.push_back(h);
    }
  }
}

ProofTree BackwardChainer::prove(Handle target) {
  const auto start = std::chrono::steady_clock::now();
  deadline_ = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(options_.max_seconds));
  stats_ = {};
  tree_ = {};
  memo_.clear();
  path_.clear();
  cuts_.clear();
  axiom_nodes_.clear();
  implication_nodes_.clear();
  collectQuantified();
  action_predicate_ = space_.findNode(AtomType::kPredicateNode, options_.action_predicate);

  const AtomType type = space_.type(target);
  const bool fill =
      isImplication(type) && space_.type(space_.outgoing(target, 0)) == AtomType::kVariableNode;
  const Result r = solve(fill ? space_.outgoing(target, 1) : target, true);
  if (r.ok) {
    tree_.found = true;
    tree_.root = r.node;
    if (fill) {
      ProofTree partial = tree_;
      std::vector<Handle> actions;
      const Handle tries = space_.addNode(AtomType::kPredicateNode, options_.action_predicate);
      for (Handle x : triedActions(space_, partial, options_.action_predicate)) {
        actions.push_back(space_.addLink(AtomType::kEvaluationLink, {tries, x}));
      }
      if (!actions.empty()) {
        const Handle tried = actions.size() == 1
                                 ? actions.front()
                                 : space_.addLink(AtomType::kSequentialAndLink, actions);
        const Handle filled = space_.addLink(type, {tried, space_.outgoing(target, 1)});
        tree_.root = addNode(filled, r.tv, Rule::kActionSequenceFill, {r.node});
      } else {
        tree_.found = false;  // proved without any action: nothing to do
      }
    }
  }
  stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return tree_;
}

double BackwardChainer::score(const TruthValue& tv) const {
  return evidenceWeighted(tv, options_.evidence_prior);
}

double BackwardChainer::bestThrough(const TruthValue& implication) const {
  const bool crisp =
      implication.strength() >= 1.0 && implication.confidence() >= options_.rules.crisp_confidence;
  // Rewriting passes the antecedent's value through: no bound short of a certain antecedent.
  if (crisp) return std::numeric_limits<double>::infinity();
  // Modus ponens' strength lies between d and sAB as sA goes from 0 to 1, its
  // confidence is at most cAB, and the score grows with both.
  const double d = options_.rules.modus_ponens_default;
  return score(TruthValue(std::max(implication.strength(), d), implication.confidence()));
}

bool BackwardChainer::overBudget() {
  if (stats_.budget_exhausted) return true;
  if (stats_.steps >= options_.max_steps ||
      ((stats_.steps & 63) == 0 && std::chrono::steady_clock::now() > deadline_)) {
    stats_.budget_exhausted = true;
  }
  return stats_.budget_exhausted;
}

std::vector<Handle> BackwardChainer::factsUsed(std::size_t node) const {
  std::vector<Handle> facts;
  std::unordered_set<std::size_t> visited;  // a sub-proof may be shared: walked once
  std::vector<std::size_t> open = {node};
  while (!open.empty()) {
    const std::size_t i = open.back();
    open.pop_back();
    if (!visited.insert(i).second) continue;
    const ProofNode& n = tree_.nodes[i];
    if (n.rule == Rule::kAxiom && !isImplication(space_.type(n.atom)) &&
        options_.context.facts.count(n.atom) &&
        std::find(facts.begin(), facts.end(), n.atom) == facts.end()) {
      facts.push_back(n.atom);
    }
    open.insert(open.end(), n.premises.begin(), n.premises.end());
  }
  return facts;
}

bool BackwardChainer::isTry(Handle atom) const {
  return action_predicate_ && space_.type(atom) == AtomType::kEvaluationLink &&
         space_.outgoing(atom).size() == 2 && space_.outgoing(atom, 0) == action_predicate_ &&
         !space_.hasVariables(atom);
}

std::size_t BackwardChainer::addNode(Handle atom, const TruthValue& tv, Rule rule,
                                     std::vector<std::size_t> premises) {
  bool acts = isTry(atom);
  for (std::size_t p : premises) acts = acts || tree_.nodes[p].acts;
  tree_.nodes.push_back({atom, tv, rule, std::move(premises), acts});
  return tree_.nodes.size() - 1;
}

std::size_t BackwardChainer::axiomNode(Handle atom) {
  auto [it, inserted] = axiom_nodes_.try_emplace(atom, 0);
  if (inserted) {
    TruthValue tv = tvOf(atom);
    if (auto d = options_.context.disappointments.find(atom);
        d != options_.context.disappointments.end()) {
      tv = withFailures(tv, d->second);
    }
    const auto derived = options_.context.instantiations.find(atom);
    if (derived == options_.context.instantiations.end()) {
      it->second = addNode(atom, tv, Rule::kAxiom, {});
    } else {
      // Shown as derived: from the instances to the kind, and back to these instances.
      const auto& d = derived->second;
      std::vector<std::size_t> instances;
      for (Handle i : d.instances) instances.push_back(axiomNode(i));
      // (Stated, not generalised here: an axiom.)
      const Rule from = instances.empty() ? Rule::kAxiom : Rule::kGeneralisation;
      std::vector<std::size_t> premises = {
          addNode(d.kind_level, d.kind_tv, from, std::move(instances))};
      for (Handle m : d.memberships) premises.push_back(axiomNode(m));
      const std::size_t node = addNode(atom, tv, Rule::kKindInstantiation, std::move(premises));
      axiom_nodes_[atom] = node;  // (the map may have grown: `it` is stale)
      return node;
    }
  }
  return it->second;
}

void BackwardChainer::consider(Candidate& best, const TruthValue& tv, Rule rule,
                               std::vector<std::size_t> premises) const {
  if (best.require_action) {
    bool acts = false;
    for (std::size_t p : premises) acts = acts || tree_.nodes[p].acts;
    if (!acts) return;
  }
  if (best.ok && score(tv) <= score(best.tv)) return;
  best.ok = true;
  best.tv = tv;
  best.rule = rule;
  best.premises = std::move(premises);
}

void BackwardChainer::tryImplication(std::size_t implication_node, Handle antecedent,
                                     Candidate& best) {
  const Result a = solve(antecedent, false);
  if (!a.ok) return;
  const TruthValue itv = tree_.nodes[implication_node].tv;
  const bool crisp = itv.strength() >= 1.0 && itv.confidence() >= options_.rules.crisp_confidence;
  if (crisp) {
    consider(best, rewriting(a.tv), Rule::kRewriting, {implication_node, a.node});
  } else {
    consider(best, modusPonens(itv, a.tv, options_.rules.modus_ponens_default), Rule::kModusPonens,
             {implication_node, a.node});
  }
}

std::optional<std::size_t> BackwardChainer::implicationNode(Handle l) {
  // The same within a search: what holds now does not change.
  if (auto it = implication_nodes_.find(l); it != implication_nodes_.end()) return it->second;
  const std::optional<std::size_t> node = applicableNode(l);
  implication_nodes_.emplace(l, node);
  return node;
}

std::optional<std::size_t> BackwardChainer::applicableNode(Handle l) {
  const std::size_t general = axiomNode(l);
  const Handle antecedent = space_.outgoing(l, 0), consequent = space_.outgoing(l, 1);
  const AtomType type = space_.type(l);
  std::span<const Handle> parts(&antecedent, 1);
  if (space_.type(antecedent) == AtomType::kSequentialAndLink) parts = space_.outgoing(antecedent);
  const ImplicationIndex::Specialisations& index = index_->specialisations(consequent);
  const auto found = index.find(parts);
  if (found == index.end()) return general;
  std::size_t best = general;
  // Each implication whose antecedent is `parts` in order with one extra condition.
  for (const auto& [s, extra] : found->second) {
    if (s == l || space_.type(s) != type) continue;
    // (Not what an action leaves as it was: those cases are not among the first's.)
    if (extra == consequent) continue;
    const TruthValue& holds = tvOf(extra);
    if (!holds.isUnknown() && holds.strength() >= 0.5) continue;
    const std::size_t specific = axiomNode(s);
    const TruthValue tv = remainder(tree_.nodes[general].tv, tree_.nodes[specific].tv);
    // All its evidence had the condition: none speaks for the present case.
    if (tv.isUnknown()) return std::nullopt;
    if (tv.strength() >= tree_.nodes[best].tv.strength()) continue;
    best = addNode(l, tv, Rule::kException, {general, specific});
  }
  return best;
}

void BackwardChainer::tryDeduction(Handle goal, Candidate& best) {
  const AtomType type = space_.type(goal);
  const Handle a = space_.outgoing(goal, 0), c = space_.outgoing(goal, 1);
  const TruthValue& ta = tvOf(a);
  const TruthValue& tc = tvOf(c);
  if (ta.isUnknown() || tc.isUnknown()) return;  // deduction needs the node probabilities
  for (Handle ab : space_.incoming(a)) {
    if (space_.type(ab) != type || space_.outgoing(ab, 0) != a) continue;
    const Handle b = space_.outgoing(ab, 1);
    if (b == c || tvOf(ab).isUnknown() || tvOf(b).isUnknown()) continue;
    const Handle bc = space_.findLink(type, {b, c});
    if (!bc || tvOf(bc).isUnknown()) continue;
    const auto tv = deduction(tvOf(ab), tvOf(bc), ta.strength(), tvOf(b).strength(), tc.strength(),
                              options_.rules.deduction_confidence_factor);
    if (tv) consider(best, *tv, Rule::kDeduction, {axiomNode(ab), axiomNode(bc)});
  }
}

BackwardChainer::Result BackwardChainer::solve(Handle goal, bool is_target, bool after_action) {
  const std::uint64_t key = (std::uint64_t{goal.index()} << 1) | (after_action ? 1 : 0);
  if (auto it = memo_.find(key); it != memo_.end()) {
    const auto& cuts = it->second.cuts;
    if (std::all_of(cuts.begin(), cuts.end(), [&](Handle c) { return path_.count(c) > 0; })) {
      cuts_.insert(cuts_.end(), cuts.begin(), cuts.end());
      return it->second.result;
    }
  }
  if (path_.count(goal)) {
    cuts_.push_back(goal);
    return {};
  }
  if (overBudget() || options_.context.unavailable.count(goal)) return {};
  ++stats_.steps;
  path_.insert(goal);
  std::vector<Handle> outer_cuts = std::exchange(cuts_, {});
  Candidate best;
  best.require_action = is_target && options_.require_action;
  const AtomType type = space_.type(goal);

  // A stored fact (the target itself must be derived, or nothing would be planned).
  if (!is_target && !after_action && !space_.hasVariables(goal) && !tvOf(goal).isUnknown()) {
    consider(best, tvOf(goal), Rule::kAxiom, {});
  }
  // CrispUnification with a quantified fact, e.g. (EvaluationLink try $X).
  for (Handle q : quantified_facts_) {
    Bindings b;
    if (space_.type(q) == type && unify(space_, q, goal, b)) {
      consider(best, crispUnification(tvOf(q)), Rule::kCrispUnification, {axiomNode(q)});
    }
  }
  // SimpleAND over the conjuncts.
  if (isConjunction(type)) {
    std::vector<TruthValue> tvs;
    std::vector<std::size_t> premises;
    bool all = true;
    bool acted = false;
    const bool sequential = type == AtomType::kSequentialAndLink;
    const std::vector<Handle> children = space_.outgoing(goal);
    std::vector<std::size_t> lasting;  // persistence implications used
    // The tries of the conjuncts before this one, each once: needed only when
    // there are facts of the present for a later conjunct's proof to rest on.
    const bool with_facts = sequential && !options_.context.facts.empty();
    std::vector<Handle> earlier_tries;
    std::unordered_set<Handle> earlier_seen;
    // `state` lasts through `t`, as far as is known: its strength is multiplied in.
    auto outlast = [&](TruthValue& tv, Handle state, Handle t) {
      const Handle seq = space_.findLink(AtomType::kSequentialAndLink, {state, t});
      const Handle keeps =
          seq ? space_.findLink(AtomType::kPredictiveImplicationLink, {seq, state}) : Handle();
      if (!keeps || tvOf(keeps).isUnknown()) return;
      const std::size_t node = axiomNode(keeps);
      tv = TruthValue(tv.strength() * tree_.nodes[node].tv.strength(),
                      std::min(tv.confidence(), tree_.nodes[node].tv.confidence()));
      lasting.push_back(node);
    };
    for (std::size_t i = 0; i < children.size(); ++i) {
      const Result r = solve(children[i], false, acted && sequential);
      if (!r.ok) {
        all = false;
        break;
      }
      acted = acted || tree_.nodes[r.node].acts;
      tvs.push_back(r.tv);
      premises.push_back(r.node);
      // (The first conjunct has nothing before it to outlast its actions.)
      if (!sequential || !tree_.nodes[r.node].acts || (i == 0 && !with_facts)) continue;
      // The tries that bring this conjunct about, each once.
      std::vector<Handle> tries;
      std::unordered_set<Handle> seen;
      for (Handle x : triedActions(space_, tree_.nodes, r.node, action_predicate_)) {
        const Handle t = space_.findLink(AtomType::kEvaluationLink, {action_predicate_, x});
        if (seen.insert(t).second) tries.push_back(t);
      }
      for (std::size_t j = 0; j < i; ++j) {
        for (Handle t : tries) {
          if (t == children[i]) continue;  // the action itself: what held as it began counts
          outlast(tvs[j], children[j], t);
        }
      }
      // What holds now, on which this conjunct's proof rests, must still hold
      // once the earlier conjuncts' actions are done: near the ball now is
      // not near it after going to the teacher first.
      if (!with_facts) continue;
      if (!earlier_tries.empty()) {
        for (Handle fact : factsUsed(r.node)) {
          for (Handle t : earlier_tries) outlast(tvs[i], fact, t);
        }
      }
      for (Handle t : tries) {
        if (earlier_seen.insert(t).second) earlier_tries.push_back(t);
      }
    }
    if (all) {
      const Rule rule = lasting.empty() ? Rule::kSimpleAnd : Rule::kSequentialAnd;
      premises.insert(premises.end(), lasting.begin(), lasting.end());
      consider(best, simpleAnd(tvs), rule, std::move(premises));
    }
  }
  // Modus ponens (or rewriting) through ground implications with this consequent,
  // the most promising first: one that cannot beat the best proof so far, whatever
  // its antecedent's proof, is not explored (branch and bound).
  struct Option {
    std::size_t node;
    Handle antecedent;
    double bound;
  };
  std::vector<Option> options;
  // (By position, not iterator: implicationNode reads the index, which may grow meanwhile.)
  const std::vector<Handle>& implications = index_->implicationsTo(goal);
  for (std::size_t i = 0, n = implications.size(); i < n; ++i) {
    const Handle l = implications[i];
    if (tvOf(l).isUnknown()) continue;
    // What needs the goal already (what an action leaves as it was) brings nothing about.
    const Handle antecedent = space_.outgoing(l, 0);
    const auto& parts = space_.outgoing(antecedent);
    if (isConjunction(space_.type(antecedent)) &&
        std::find(parts.begin(), parts.end(), goal) != parts.end()) {
      continue;
    }
    if (const auto node = implicationNode(l)) {
      options.push_back({*node, antecedent, bestThrough(tree_.nodes[*node].tv)});
    }
  }
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.bound > b.bound; });
  for (const Option& o : options) {
    if (best.ok && o.bound <= score(best.tv)) break;
    tryImplication(o.node, o.antecedent, best);
  }
  // ...and through quantified ones, instantiated by CrispUnification.
  for (Handle l : quantified_implications_) {
    Bindings b;
    if (!unify(space_, space_.outgoing(l, 1), goal, b)) continue;
    const Handle instance = substitute(space_, l, b);
    const std::size_t node =
        addNode(instance, crispUnification(tvOf(l)), Rule::kCrispUnification, {axiomNode(l)});
    tryImplication(node, space_.outgoing(instance, 0), best);
  }
  // Deduction over implications and over inheritance (ball-1 -> ball -> toy) alike.
  if ((isImplication(type) || type == AtomType::kInheritanceLink) && !space_.hasVariables(goal)) {
    tryDeduction(goal, best);
  }

  path_.erase(goal);
  std::erase(cuts_, goal);
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  Result result;
  if (best.ok) {
    result = {true, addNode(goal, best.tv, best.rule, std::move(best.premises)), best.tv};
    ++stats_.proved;
  }
  ++stats_.goals;
  memo_[key] = {result, cuts_};
  outer_cuts.insert(outer_cuts.end(), cuts_.begin(), cuts_.end());
  cuts_ = std::move(outer_cuts);
  return result;
}

}  // namespace fetchworld::agent::pln
