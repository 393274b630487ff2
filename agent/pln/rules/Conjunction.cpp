#include <algorithm>
#include <unordered_set>

#include "agent/pln/Formulas.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {
namespace {

// The proofs of a conjunction's conjuncts, and the persistence implications
// (PredImp(SeqAnd(S, try A), S)) that discounted its earlier states.
struct Conjuncts {
  std::vector<TruthValue> tvs;
  std::vector<std::size_t> premises;
  std::vector<std::size_t> lasting;
};

// `state` lasts through try `t`, as far as is known: its strength is multiplied into `tv`.
void outlast(BackwardChainer& chainer, Conjuncts& c, TruthValue& tv, Handle state, Handle t) {
  AtomSpace& space = chainer.space();
  const Handle seq = space.findLink(AtomType::kSequentialAndLink, {state, t});
  const Handle keeps =
      seq ? space.findLink(AtomType::kPredictiveImplicationLink, {seq, state}) : Handle();
  if (!keeps || chainer.tvOf(keeps).isUnknown()) return;
  const std::size_t node = chainer.axiomNode(keeps);
  const TruthValue& kept = chainer.tree().nodes[node].tv;
  tv = TruthValue(tv.strength() * kept.strength(), std::min(tv.confidence(), kept.confidence()));
  c.lasting.push_back(node);
}

// The tries that bring about the sub-proof at `node`, each once.
std::vector<Handle> triesOf(BackwardChainer& chainer, std::size_t node) {
  AtomSpace& space = chainer.space();
  std::vector<Handle> tries;
  std::unordered_set<Handle> seen;
  for (Handle x : triedActions(space, chainer.tree().nodes, node, chainer.actionPredicate())) {
    const Handle t = space.findLink(AtomType::kEvaluationLink, {chainer.actionPredicate(), x});
    if (seen.insert(t).second) tries.push_back(t);
  }
  return tries;
}

}  // namespace

void byConjunction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  if (!isConjunction(g.type)) return;
  const bool sequential = g.type == AtomType::kSequentialAndLink;
  const std::vector<Handle> children = chainer.space().outgoing(g.atom);
  Conjuncts c;
  bool acted = false;
  // The tries of the conjuncts before this one, each once: needed only when
  // there are facts of the present for a later conjunct's proof to rest on.
  const bool with_facts = sequential && !chainer.options().context.facts.empty();
  std::vector<Handle> earlier_tries;
  std::unordered_set<Handle> earlier_seen;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const BackwardChainer::Result r = chainer.solve(children[i], false, acted && sequential);
    if (!r.ok) return;
    const bool acts = chainer.tree().nodes[r.node].acts;
    acted = acted || acts;
    c.tvs.push_back(r.tv);
    c.premises.push_back(r.node);
    // (The first conjunct has nothing before it to outlast its actions.)
    if (!sequential || !acts || (i == 0 && !with_facts)) continue;
    const std::vector<Handle> tries = triesOf(chainer, r.node);
    for (std::size_t j = 0; j < i; ++j) {
      for (Handle t : tries) {
        if (t == children[i]) continue;  // the action itself: what held as it began counts
        outlast(chainer, c, c.tvs[j], children[j], t);
      }
    }
    // What holds now, on which this conjunct's proof rests, must still hold
    // once the earlier conjuncts' actions are done: near the ball now is
    // not near it after going to the teacher first.
    if (!with_facts) continue;
    if (!earlier_tries.empty()) {
      for (Handle fact : chainer.factsUsed(r.node)) {
        for (Handle t : earlier_tries) outlast(chainer, c, c.tvs[i], fact, t);
      }
    }
    for (Handle t : tries) {
      if (earlier_seen.insert(t).second) earlier_tries.push_back(t);
    }
  }
  const Rule rule = c.lasting.empty() ? Rule::kSimpleAnd : Rule::kSequentialAnd;
  c.premises.insert(c.premises.end(), c.lasting.begin(), c.lasting.end());
  chainer.consider(best, simpleAnd(c.tvs), rule, std::move(c.premises));
}

}  // namespace fetchworld::agent::pln::rules
