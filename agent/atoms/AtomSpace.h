#pragma once
// The agent's knowledge store: typed nodes, unique by type and name, and typed
// links, unique by type and outgoing set (ordered, except for the unordered
// types: AndLink, OrLink); each atom has a truth value and an incoming set.
// A one-argument evaluation is stored without a ListLink around the argument. Atoms are never
// removed during a run, so a Handle stays valid for the AtomSpace's lifetime.

#include <algorithm>
#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/atoms/AtomType.h"
#include "agent/atoms/TruthValue.h"

namespace fetchworld::agent {

// A typed index into one AtomSpace.
class Handle {
 public:
  constexpr Handle() = default;
  constexpr explicit Handle(std::uint32_t index) : index_(index) {}
  constexpr bool valid() const { return index_ != kInvalid; }
  constexpr explicit operator bool() const { return valid(); }
  constexpr std::uint32_t index() const { return index_; }
  constexpr auto operator<=>(const Handle&) const = default;

 private:
  static constexpr std::uint32_t kInvalid = 0xffffffffu;
  std::uint32_t index_ = kInvalid;
};

// Reserved for economic attention allocation; nothing reads it yet.
struct AttentionValue {
  std::int16_t sti = 0;
  std::int16_t lti = 0;
};

class AtomSpace {
 public:
  // Adds a node, or returns the existing one of that type and name.
  Handle addNode(AtomType type, std::string_view name);
  // Adds a link, or returns the existing one. Throws std::invalid_argument for
  // a node type or an invalid outgoing handle.
  Handle addLink(AtomType type, std::vector<Handle> outgoing);

  // Lookups that never add; an invalid Handle when absent.
  Handle findNode(AtomType type, std::string_view name) const;
  Handle findLink(AtomType type, std::span<const Handle> outgoing) const;
  Handle findLink(AtomType type, const std::vector<Handle>& outgoing) const {
    return findLink(type, std::span<const Handle>(outgoing));
  }
  Handle findLink(AtomType type, std::initializer_list<Handle> outgoing) const {
    return findLink(type, std::span<const Handle>(outgoing.begin(), outgoing.size()));
  }

  AtomType type(Handle h) const { return atoms_.at(h.index()).type; }
  bool isNode(Handle h) const { return agent::isNode(type(h)); }
  const std::string& name(Handle h) const { return atoms_.at(h.index()).name; }
  const std::vector<Handle>& outgoing(Handle h) const { return atoms_.at(h.index()).outgoing; }
  const std::vector<Handle>& incoming(Handle h) const { return atoms_.at(h.index()).incoming; }
  Handle outgoing(Handle h, std::size_t i) const { return outgoing(h).at(i); }
  // True when a VariableNode occurs anywhere in the atom.
  bool hasVariables(Handle h) const { return atoms_.at(h.index()).has_variables; }

  const TruthValue& truthValue(Handle h) const { return atoms_.at(h.index()).tv; }
  void setTruthValue(Handle h, const TruthValue& tv);
  AttentionValue& attention(Handle h) { return atoms_.at(h.index()).av; }

  const std::vector<Handle>& ofType(AtomType type) const {
    return by_type_[static_cast<std::size_t>(type)];
  }
  // Atoms that contain a VariableNode (quantified knowledge), in insertion order.
  const std::vector<Handle>& withVariables() const { return with_variables_; }
  // Those of them that were ever given a truth value (most never are: the
  // forms of kind-level knowledge, say), in insertion order.
  const std::vector<Handle>& withVariablesValued() const { return with_variables_valued_; }
  std::size_t size() const { return atoms_.size(); }
  // Every atom in insertion order; an atom's outgoing atoms come before it.
  std::vector<Handle> all() const;

 private:
  // The one form a link is stored in (see the top of this file).
  void canonicalize(AtomType type, std::vector<Handle>& outgoing) const;
  bool needsCanonical(AtomType type, std::span<const Handle> outgoing) const;

  struct Atom {
    AtomType type;
    std::string name;
    std::vector<Handle> outgoing;
    std::vector<Handle> incoming;
    TruthValue tv;
    AttentionValue av;
    bool has_variables = false;
  };
  struct LinkKey {
    AtomType type;
    std::vector<Handle> outgoing;
  };
  // A key looked up without copying its outgoing set (findLink is called often).
  struct LinkKeyView {
    AtomType type;
    std::span<const Handle> outgoing;
    LinkKeyView(AtomType t, std::span<const Handle> o) : type(t), outgoing(o) {}
    LinkKeyView(const LinkKey& k) : type(k.type), outgoing(k.outgoing) {}  // NOLINT: implicit
  };
  struct LinkKeyHash {
    using is_transparent = void;
    std::size_t operator()(LinkKeyView k) const;
  };
  struct LinkKeyEqual {
    using is_transparent = void;
    bool operator()(LinkKeyView a, LinkKeyView b) const {
      return a.type == b.type &&
             std::equal(a.outgoing.begin(), a.outgoing.end(), b.outgoing.begin(), b.outgoing.end());
    }
  };

  std::deque<Atom> atoms_;  // a deque: references to atoms stay valid as atoms are added
  std::unordered_map<std::string, Handle> nodes_;  // key: type byte + name
  std::unordered_map<LinkKey, Handle, LinkKeyHash, LinkKeyEqual> links_;
  std::vector<Handle> by_type_[kAtomTypeCount];
  std::vector<Handle> with_variables_;
  std::vector<Handle> with_variables_valued_;  // sorted, as handles are made in order
};

}  // namespace fetchworld::agent

template <>
struct std::hash<fetchworld::agent::Handle> {
  std::size_t operator()(const fetchworld::agent::Handle& h) const noexcept { return h.index(); }
};

namespace fetchworld::agent {
// A hash of a sequence of handles (an outgoing set, a binding), for unordered maps keyed by one.
struct HandleSequenceHash {
  std::size_t operator()(const std::vector<Handle>& v) const noexcept {
    std::size_t h = v.size();
    for (Handle x : v) h = h * 0x9e3779b97f4a7c15ull + x.index();
    return h;
  }
};

// Whether `node` is `h` or occurs anywhere inside it.
bool occursIn(const AtomSpace& space, Handle h, Handle node);

}  // namespace fetchworld::agent
