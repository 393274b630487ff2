#include "agent/pln/BackwardChainer.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <utility>

#include "agent/pln/Schematizer.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln {

ChainerOptions ChainerOptions::query() {
  ChainerOptions o;
  o.rule_set = &rules::allRules();
  o.derive_target = false;
  o.revise_stored = true;
  return o;
}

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
  stored_.clear();
  depth_ = 0;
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

double BackwardChainer::termProbability(Handle h) const {
  const TruthValue& tv = tvOf(h);
  return tv.isUnknown() ? options_.rules.default_term_probability : tv.strength();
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

const std::vector<Handle>& BackwardChainer::stored(Handle atom, AtomType type,
                                                   std::size_t position) {
  const std::uint64_t key = (std::uint64_t{atom.index()} << 9) |
                            (std::uint64_t{static_cast<unsigned char>(type)} << 1) | position;
  auto [it, inserted] = stored_.try_emplace(key);
  if (inserted) {
    for (Handle l : space_.incoming(atom)) {
      if (space_.type(l) == type && space_.outgoing(l).size() == 2 &&
          space_.outgoing(l, position) == atom && !tvOf(l).isUnknown()) {
        it->second.push_back(l);
      }
    }
  }
  return it->second;
}

bool BackwardChainer::usable(Handle premise) {
  if (!path_.count(premise)) return true;
  cuts_.push_back(premise);
  return false;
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
  if (best.offered) best.offered->push_back({tv, rule, premises});
  if (best.ok && score(tv) <= score(best.tv)) return;
  best.ok = true;
  best.tv = tv;
  best.rule = rule;
  best.premises = std::move(premises);
}

std::optional<std::size_t> BackwardChainer::implicationNode(Handle l) {
  // The same within a search: what holds now does not change.
  if (auto it = implication_nodes_.find(l); it != implication_nodes_.end()) return it->second;
  const std::optional<std::size_t> node = rules::exception(*this, l);
  implication_nodes_.emplace(l, node);
  return node;
}

std::optional<BackwardChainer::Result> BackwardChainer::revised(Handle goal,
                                                                const std::vector<Proof>& offered) {
  const Proof* stored = nullptr;
  const Proof* derived = nullptr;
  for (const Proof& p : offered) {
    if (p.rule == Rule::kAxiom && p.premises.empty()) {
      stored = &p;
    } else if (!derived || score(p.tv) > score(derived->tv)) {
      derived = &p;
    }
  }
  if (!stored || !derived) return std::nullopt;
  const TruthValue tv = revision(stored->tv, derived->tv, options_.rules.revision_overlap);
  const std::size_t s = addNode(goal, stored->tv, Rule::kAxiom, {});
  const std::size_t d = addNode(goal, derived->tv, derived->rule, derived->premises);
  return Result{true, addNode(goal, tv, Rule::kRevision, {s, d}), tv};
}

BackwardChainer::Result BackwardChainer::solve(Handle goal, bool is_target, bool after_action) {
  // (With a depth limit, a goal's proof depends on how deep it is met.)
  const std::uint64_t key = (std::uint64_t{goal.index()} << 1) | (after_action ? 1 : 0) |
                            (options_.max_depth ? std::uint64_t{depth_} << 33 : 0);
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
  if (options_.max_depth && depth_ > options_.max_depth) return {};
  ++stats_.steps;
  path_.insert(goal);
  std::vector<Handle> outer_cuts = std::exchange(cuts_, {});
  Candidate best;
  best.require_action = is_target && options_.require_action;
  std::vector<Proof> offered;
  const bool all = is_target && options_.all_proofs;
  if (options_.revise_stored || all) best.offered = &offered;
  const Goal g{goal, space_.type(goal), is_target, after_action};
  ++depth_;  // (the depth of this goal's sub-goals)
  for (const rules::RuleStep& rule :
       options_.rule_set ? *options_.rule_set : rules::planningRules()) {
    rule.apply(*this, g, best);
  }
  --depth_;

  path_.erase(goal);
  std::erase(cuts_, goal);
  std::sort(cuts_.begin(), cuts_.end());
  cuts_.erase(std::unique(cuts_.begin(), cuts_.end()), cuts_.end());
  Result result;
  if (best.ok) {
    const auto r = options_.revise_stored ? revised(goal, offered) : std::nullopt;
    result = r ? *r : Result{true, addNode(goal, best.tv, best.rule, best.premises), best.tv};
    ++stats_.proved;
  }
  if (all) {
    std::stable_sort(offered.begin(), offered.end(),
                     [&](const Proof& a, const Proof& b) { return score(a.tv) > score(b.tv); });
    for (const Proof& p : offered)
      tree_.alternatives.push_back(addNode(goal, p.tv, p.rule, p.premises));
  }
  ++stats_.goals;
  memo_[key] = {result, cuts_};
  outer_cuts.insert(outer_cuts.end(), cuts_.begin(), cuts_.end());
  cuts_ = std::move(outer_cuts);
  return result;
}

}  // namespace fetchworld::agent::pln
