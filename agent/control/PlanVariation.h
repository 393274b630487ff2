#pragma once
// Variations on knowledge that keeps disappointing. When an implication the
// agent followed no longer brings its consequent (the teacher now rewards
// another place, another object), the likeliest change is in what the plan
// acted on, not in its shape: the implication's antecedent with one instance
// in it put in place of another at hand (the crate in the teacher's place) is
// a plan worth a try, as MOSES would vary a procedure, and far likelier than
// a random walk to stumble on the same sequence of actions. Variants are
// tried least tried first, so that each gets its turn, and each at most a few
// times: one that failed that often is no better than any other exploration.
// A variant may rename more than one atom (an analogy, pln/Analogy.h: a word
// and its object together); its tries and outcomes are kept the same way.

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/pln/Analogy.h"

namespace fetchworld::agent {

class PlanVariation {
 public:
  struct Variant {
    Handle antecedent;  // the implication's antecedent renamed
    pln::Renaming renaming;
  };
  // The variant on `implication`, `renaming` applied to its antecedent.
  static Variant of(AtomSpace& space, Handle implication, pln::Renaming renaming);
  // "ball-1 in the place of block-1, ...".
  static std::string describe(const AtomSpace& space, const Variant& variant);
  // The variants of `implication`'s antecedent: each instance of `at_hand` in
  // it replaced by each other instance of `at_hand` not in it, least tried
  // first, ties in random order, those tried `max_tries` times left out. None
  // when the implication names none of them.
  std::vector<Variant> variants(AtomSpace& space, Handle implication,
                                const std::vector<Handle>& at_hand, std::size_t max_tries,
                                std::mt19937_64& rng) const;
  // Counts `weight` tries of it (a whole try is 1).
  void tried(Handle implication, const Variant& variant, double weight);
  // Whether it brought the goal when followed to its end, in `given` (the
  // facts the agent did not bring about: the words heard). A variation that
  // did is what to do in the implication's place (win-stay) in the same
  // given facts, until it fails there once (lose-shift), however often it was tried.
  void outcome(Handle implication, const Variant& variant, const std::vector<Handle>& given,
               bool brought);
  // The variation on `implication` that brought the goal last in `given`, if it has not failed
  // since.
  std::optional<Variant> confirmed(AtomSpace& space, Handle implication,
                                   const std::vector<Handle>& given) const;
  double tries(Handle implication, const Variant& variant) const;
  using Key = std::pair<Handle, pln::Renaming>;  // implication, renaming
  const std::map<Key, double>& all() const { return tries_; }

 private:
  std::map<Key, double> tries_;
  // (implication, given) -> renaming
  std::map<std::pair<Handle, std::vector<Handle>>, pln::Renaming> confirmed_;
};

}  // namespace fetchworld::agent
