#pragma once
// What a backward-chaining search looks up about the implications of an
// AtomSpace, kept between searches: atoms are never removed from an
// AtomSpace and never change their outgoing sets, so what was indexed stays
// true and only atoms added since are read. Truth values are not indexed
// (they change with every frame's evidence, and a search's Overlay changes
// them again): a search filters what it finds here by its own.

#include <algorithm>
#include <cstddef>
#include <span>
#include <unordered_map>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent::pln {

class ImplicationIndex {
 public:
  struct Specialisation {
    Handle implication;
    Handle extra;  // the condition it has beyond the shorter sequence
  };
  // (Looked up by a span of the antecedent's outgoing set: no copy.)
  struct SequenceHash {
    using is_transparent = void;
    std::size_t operator()(std::span<const Handle> v) const noexcept;
  };
  struct SequenceEqual {
    using is_transparent = void;
    bool operator()(std::span<const Handle> a, std::span<const Handle> b) const noexcept {
      return std::equal(a.begin(), a.end(), b.begin(), b.end());
    }
  };
  using Specialisations = std::unordered_map<std::vector<Handle>, std::vector<Specialisation>,
                                             SequenceHash, SequenceEqual>;

  explicit ImplicationIndex(const AtomSpace& space) : space_(space) {}

  // The implications to `consequent` whose antecedent is a SequentialAnd of
  // two or more conditions, by that sequence less one of them, in the order
  // the implications were added: what the ExceptionRule looks up to find the
  // implications more specific than one.
  const Specialisations& specialisations(Handle consequent) { return read(consequent).index; }

  // The implications whose consequent is `consequent`, in the order added.
  // (The vector stays the same object as the index grows; its elements may move.)
  const std::vector<Handle>& implicationsTo(Handle consequent) { return read(consequent).to; }

  const AtomSpace& space() const { return space_; }

 private:
  struct ByConsequent {
    std::size_t read = 0;  // of the consequent's incoming set
    std::vector<Handle> to;
    Specialisations index;
  };
  // The entry of `consequent`, with the atoms added since it was last read.
  ByConsequent& read(Handle consequent);

  const AtomSpace& space_;
  std::unordered_map<Handle, ByConsequent> by_consequent_;
};

}  // namespace fetchworld::agent::pln
