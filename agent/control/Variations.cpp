#include "agent/control/Variations.h"

#include <algorithm>

#include "agent/pln/Formulas.h"

namespace fetchworld::agent {

Variations::Variations(VariationOptions options, Reads reads, std::uint64_t seed)
    : options_(options), reads_(reads), rng_(seed) {}

std::optional<VariedPlan> Variations::planned(Handle implication, const PlanVariation::Variant& v,
                                              const pln::ChainerOptions& o) {
  pln::BackwardChainer chainer(reads_.space, o, &reads_.index);
  pln::ProofTree proof = chainer.prove(v.antecedent);
  if (!proof.found) return std::nullopt;
  pln::Schema schema = pln::schematize(reads_.space, proof, o.action_predicate);
  const bool can = !schema.steps.empty() &&
                   std::all_of(schema.steps.begin(), schema.steps.end(),
                               [&](const auto& step) { return reads_.actions.named(step.action); });
  if (!can) return std::nullopt;
  return VariedPlan{v, implication, std::move(schema), std::move(proof)};
}

std::optional<VariedPlan> Variations::vary(Handle implication, const pln::ChainerOptions& o,
                                           const std::vector<Handle>& at_hand) {
  std::size_t proofs = 0;
  for (const auto& v :
       variation_.variants(reads_.space, implication, at_hand, options_.tries, rng_)) {
    if (proofs++ == options_.proofs) break;
    if (auto varied = planned(implication, v, o)) return varied;
  }
  return std::nullopt;
}

std::vector<Handle> Variations::goalImplications() {
  // Links are never removed: only those added since the last call are new.
  const AtomSpace& space = reads_.space;
  const auto& all = space.ofType(AtomType::kPredictiveImplicationLink);
  for (; goal_links_seen_ < all.size(); ++goal_links_seen_) {
    const Handle h = all[goal_links_seen_];
    const auto& parts = space.outgoing(h);
    if (parts.size() == 2 && parts[1] == goal_ && !space.hasVariables(h)) goal_links_.push_back(h);
  }
  std::vector<Handle> out;
  for (Handle h : goal_links_) {
    if (!space.truthValue(h).isUnknown()) out.push_back(h);
  }
  return out;
}

std::vector<Variations::Candidate> Variations::candidates(const std::vector<Handle>& cues,
                                                          const std::vector<Handle>& at_hand,
                                                          double evidence_prior) {
  const AtomSpace& space = reads_.space;
  const auto holds = [&](Handle c) { return std::binary_search(cues.begin(), cues.end(), c); };
  const auto isCue = [this](Handle a) { return reads_.present.isCue(a); };
  const std::vector<Handle> implications = goalImplications();
  const auto& analogies = analogies_.analogies(space, implications, isCue);
  std::vector<Candidate> out;
  if (analogies.empty()) return out;
  exclusive_.clear();
  for (Handle h : implications) {
    // What holds where it was learned (not in doubt there) is carried, the strongest first.
    const double s = pln::evidenceWeighted(space.truthValue(h), evidence_prior);
    if (reads_.expectations.inDoubt(h)) continue;
    std::vector<Handle> own;
    for (Handle e : pln::antecedentElements(space, space.outgoing(h).front())) {
      if (isCue(e)) own.push_back(e);
    }
    // (One whose cues all hold applies as it is.)
    if (own.empty() || std::all_of(own.begin(), own.end(), holds)) continue;
    for (const auto& a : analogies) {
      const bool carried = std::all_of(own.begin(), own.end(), [&](Handle c) {
        const Handle r = pln::findRenamed(space, c, a.renaming);
        return r && holds(r);
      });
      if (!carried) continue;
      const double t = variation_.tries(h, {Handle(), a.renaming});
      if (t >= static_cast<double>(options_.tries)) continue;
      out.push_back({h, s, &a, t});
    }
    // A word heard now that no analogy pairs with anything yet: mutual exclusivity.
    if (own.size() != 1) continue;
    for (Handle cue : cues) {
      for (auto& r : pln::exclusiveRenamings(space, own.front(), cue, analogies, at_hand,
                                             space.outgoing(h).front())) {
        const double t = variation_.tries(h, {Handle(), r});
        if (t >= static_cast<double>(options_.tries)) continue;
        exclusive_.push_back({std::move(r), 0});
        out.push_back({h, s, &exclusive_.back(), t});
      }
    }
  }
  return out;
}

std::optional<VariedPlan> Variations::analogize(const pln::ChainerOptions& o, double now,
                                                const std::vector<Handle>& facts,
                                                const std::vector<Handle>& at_hand) {
  std::vector<Handle> cues;
  for (Handle f : facts) {
    if (reads_.present.isCue(f)) cues.push_back(f);
  }
  if (cues.empty()) return std::nullopt;
  std::sort(cues.begin(), cues.end());
  std::vector<Candidate> candidates = this->candidates(cues, at_hand, o.evidence_prior);
  // The strongest knowledge first, by the analogy most pairs show, least tried first.
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
    if (x.strength != y.strength) return x.strength > y.strength;
    if (x.analogy->pairs != y.analogy->pairs) return x.analogy->pairs > y.analogy->pairs;
    return x.tries < y.tries;
  });
  const AtomSpace& space = reads_.space;
  std::size_t proofs = 0;
  for (const Candidate& c : candidates) {
    if (proofs == options_.proofs) break;
    // What could not be planned waits a while (most often, what could not be
    // planned needs an action that failed, and is left out of plans for as long).
    const PlanVariation::Key key{c.implication, c.analogy->renaming};
    if (const auto f = unplannable_.find(key);
        f != unplannable_.end() && now - f->second < options_.unplannable_wait) {
      continue;
    }
    // (Nor is one worth a proof whose own try is left out now.)
    const auto elements = pln::antecedentElements(space, space.outgoing(c.implication).front());
    const bool left_out = std::any_of(elements.begin(), elements.end(), [&](Handle e) {
      const Handle r = pln::findRenamed(space, e, c.analogy->renaming);
      return r && o.context.unavailable.count(r);
    });
    if (left_out) continue;
    ++proofs;
    const auto v = PlanVariation::of(reads_.space, c.implication, c.analogy->renaming);
    if (auto varied = planned(c.implication, v, o)) return varied;
    unplannable_[key] = now;
  }
  return std::nullopt;
}

std::optional<VariedPlan> Variations::confirmedAnalogy(const pln::ChainerOptions& o,
                                                       const std::vector<Handle>& given) {
  for (Handle h : goalImplications()) {
    // Only an analogy's: a variation on an implication whose cues hold now is vary()'s.
    bool cues_hold = true;
    for (Handle e : pln::antecedentElements(reads_.space, reads_.space.outgoing(h).front())) {
      if (reads_.present.isCue(e) && !std::binary_search(given.begin(), given.end(), e)) {
        cues_hold = false;
      }
    }
    if (cues_hold) continue;
    if (auto varied = confirmed(h, o, given)) return varied;
  }
  return std::nullopt;
}

std::optional<VariedPlan> Variations::confirmed(Handle implication, const pln::ChainerOptions& o,
                                                const std::vector<Handle>& given) {
  if (auto v = variation_.confirmed(reads_.space, implication, given)) {
    return planned(implication, *v, o);
  }
  return std::nullopt;
}

bool Variations::drawFollow() {
  return std::uniform_real_distribution<double>(0, 1)(rng_) < options_.chance;
}

void Variations::tried(const FollowedVariation& v, double weight) {
  variation_.tried(v.implication, v.variant, weight);
}

void Variations::outcome(const FollowedVariation& v, bool brought) {
  variation_.outcome(v.implication, v.variant, v.given, brought);
}

}  // namespace fetchworld::agent
