#pragma once
// What holds of one case, carried to a parallel one (structure mapping). Two
// implications that are the same but for a one-to-one renaming of concepts,
//   SeqAnd(Told block, near(me, block-1), try lift block-1) => Reward
//   SeqAnd(Told ball, near(me, ball-1), try lift ball-1) => Reward,
// show that the renamed concepts play the same parts in them: here, that a
// word goes with an object. What is known of one side alone (what brought the
// reward under one word) is then a hypothesis for the other side, renamed as
// a whole, the word and its object together; a variation of one object at a
// time cannot reach it, since under the other word no proof passes through
// the knowledge of the first.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

// Pairs (from, to) of distinct concepts, sorted by `from`.
using Renaming = std::vector<std::pair<Handle, Handle>>;

// The renaming of ConceptNodes under which `a` becomes `b`, if there is one:
// each concept of `a` goes to one of `b`, no two to the same one, and all
// else is equal. (Possibly empty: `a` is `b`.) The elements of a
// SequentialAnd before its last are matched in any order, as those of an
// unordered link are: a mined antecedent's context is a set
// (PatternMiner.h), written in the order its states began in one case.
std::optional<Renaming> parallelRenaming(const AtomSpace& space, Handle a, Handle b);

// `h` under `renaming` if that atom is in the space; none otherwise. Never
// adds (Unifier.h's `replaced` adds).
Handle findRenamed(const AtomSpace& space, Handle h, const Renaming& renaming);

// The renamings that parallel pairs of implications show.
class AnalogyFinder {
 public:
  struct Analogy {
    Renaming renaming;
    std::size_t pairs = 0;  // pairs of implications that show it
  };
  // Of the pairs among `implications` and those given before that are
  // parallel under a renaming of a concept in one of their antecedent's
  // `marked` elements (an antecedent is a SequentialAnd of elements, or an
  // element), each renaming both ways, most pairs first. An implication is
  // compared once, when it is first given, and only with those of its shape
  // (all but its concepts the same): a pair stays evidence of its analogy.
  const std::vector<Analogy>& analogies(const AtomSpace& space,
                                        const std::vector<Handle>& implications,
                                        const std::function<bool(Handle)>& marked);
  // The same, as of the last call.
  const std::vector<Analogy>& found() const { return analogies_; }

 private:
  std::unordered_set<Handle> seen_;
  std::unordered_map<std::uint64_t, std::vector<Handle>> by_shape_;
  std::map<Renaming, std::size_t> pairs_;
  std::vector<Analogy> analogies_;
};

// Mutual exclusivity, for a word that no analogy pairs with anything yet:
// the renamings of `from` (an element of a case, Told ball) into `to` (Told
// block) that also take each concept paired with one of from's in
// `analogies` (ball-1, which goes with "ball") to a concept among
// `candidates` that no analogy pairs with anything and `source` (the
// knowledge to be carried) does not name: a new word is likelier to name a
// thing that has no name yet. None when `to`'s concepts are in an analogy
// (what they go with is known) or from's are in none.
std::vector<Renaming> exclusiveRenamings(const AtomSpace& space, Handle from, Handle to,
                                         const std::vector<AnalogyFinder::Analogy>& analogies,
                                         const std::vector<Handle>& candidates, Handle source);

// The top-level elements of an antecedent: a SequentialAnd's or AndLink's
// outgoing set, or the antecedent itself.
std::vector<Handle> antecedentElements(const AtomSpace& space, Handle antecedent);

}  // namespace fetchworld::agent::pln
