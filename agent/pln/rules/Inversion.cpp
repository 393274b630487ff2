#include "agent/pln/Formulas.h"
#include "agent/pln/rules/Rules.h"

namespace fetchworld::agent::pln::rules {

constexpr Rule kInversion{"InversionRule"};
constexpr Rule kInduction{"InductionRule"};
constexpr Rule kAbduction{"AbductionRule"};
namespace {
// Bayes' rule holds for conditional probabilities, not for what follows in time.
bool invertible(AtomType type) {
  return type == AtomType::kInheritanceLink || type == AtomType::kImplicationLink;
}

// The pairs of stored links of `type` between A and C and a third term X
// that is at `x_at` in both: X->A, X->C (0) or A->X, C->X (1); each pair (A's, C's).
// The shorter of the two lists is walked, the other side looked up.
std::vector<std::pair<Handle, Handle>> linksThrough(BackwardChainer& chainer, AtomType type,
                                                    Handle a, Handle c, std::size_t x_at) {
  AtomSpace& space = chainer.space();
  const auto& of_a = x_at == 0 ? chainer.storedTo(a, type) : chainer.storedFrom(a, type);
  const auto& of_c = x_at == 0 ? chainer.storedTo(c, type) : chainer.storedFrom(c, type);
  const bool walk_a = of_a.size() <= of_c.size();
  const Handle other_end = walk_a ? c : a;
  std::vector<std::pair<Handle, Handle>> pairs;
  for (Handle l : walk_a ? of_a : of_c) {
    const Handle x = space.outgoing(l, x_at);
    if (x == a || x == c) continue;
    const Handle m =
        x_at == 0 ? space.findLink(type, {x, other_end}) : space.findLink(type, {other_end, x});
    if (!m || chainer.tvOf(m).isUnknown()) continue;
    pairs.emplace_back(walk_a ? l : m, walk_a ? m : l);
  }
  return pairs;
}
}  // namespace

std::optional<std::size_t> invertedNode(BackwardChainer& chainer, std::size_t ab) {
  AtomSpace& space = chainer.space();
  const ProofNode& n = chainer.tree().nodes[ab];
  const Handle a = space.outgoing(n.atom, 0), b = space.outgoing(n.atom, 1);
  const auto tv = pln::inversion(n.tv, chainer.termProbability(a), chainer.termProbability(b),
                                 chainer.options().rules.deduction_confidence_factor);
  if (!tv) return std::nullopt;
  return chainer.addNode(space.addLink(space.type(n.atom), {b, a}), *tv, kInversion, {ab});
}

void byInversion(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  // Where A->B is known itself, B->A is no further evidence: both count the
  // same cases, those of A and B (revised together they would count them twice).
  if (!invertible(g.type) || space.hasVariables(g.atom) || !chainer.tvOf(g.atom).isUnknown()) {
    return;
  }
  // B->A proved (stored or derived; its own inversion, back to the goal, is a cycle and cut).
  const BackwardChainer::Result ba = chainer.solve(
      space.addLink(g.type, {space.outgoing(g.atom, 1), space.outgoing(g.atom, 0)}), false);
  if (!ba.ok) return;
  if (const auto node = invertedNode(chainer, ba.node)) {
    const ProofNode& n = chainer.tree().nodes[*node];
    chainer.consider(best, n.tv, kInversion, n.premises);
  }
}

void byInduction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (!invertible(g.type) || space.hasVariables(g.atom)) return;
  // B->A and B->C: a common cause of A and C.
  for (const auto& [ba, bc] :
       linksThrough(chainer, g.type, space.outgoing(g.atom, 0), space.outgoing(g.atom, 1), 0)) {
    if (!chainer.usable(ba) || !chainer.usable(bc)) continue;
    if (const auto ab = invertedNode(chainer, chainer.axiomNode(ba))) {
      deduce(chainer, g.atom, *ab, chainer.axiomNode(bc), kInduction, best);
    }
  }
}

void byAbduction(BackwardChainer& chainer, const Goal& g, Candidate& best) {
  AtomSpace& space = chainer.space();
  if (!invertible(g.type) || space.hasVariables(g.atom)) return;
  // A->B and C->B: what A and C have in common.
  for (const auto& [ab, cb] :
       linksThrough(chainer, g.type, space.outgoing(g.atom, 0), space.outgoing(g.atom, 1), 1)) {
    if (!chainer.usable(ab) || !chainer.usable(cb)) continue;
    if (const auto bc = invertedNode(chainer, chainer.axiomNode(cb))) {
      deduce(chainer, g.atom, chainer.axiomNode(ab), *bc, kAbduction, best);
    }
  }
}

}  // namespace fetchworld::agent::pln::rules
