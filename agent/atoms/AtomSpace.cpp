#include "agent/atoms/AtomSpace.h"

#include <algorithm>
#include <stdexcept>

namespace fetchworld::agent {
namespace {
std::string nodeKey(AtomType type, std::string_view name) {
  std::string key(1, static_cast<char>(type));
  key.append(name);
  return key;
}
}  // namespace

std::size_t AtomSpace::LinkKeyHash::operator()(LinkKeyView k) const {
  std::size_t h = static_cast<std::size_t>(k.type) * 0x9e3779b97f4a7c15ull;
  for (Handle o : k.outgoing) h = (h ^ o.index()) * 0x100000001b3ull;
  return h;
}

Handle AtomSpace::addNode(AtomType type, std::string_view name) {
  if (!agent::isNode(type)) throw std::invalid_argument("addNode needs a node type");
  auto [it, inserted] = nodes_.try_emplace(nodeKey(type, name), Handle());
  if (!inserted) return it->second;
  const Handle h(static_cast<std::uint32_t>(atoms_.size()));
  Atom atom;
  atom.type = type;
  atom.name = std::string(name);
  atom.has_variables = type == AtomType::kVariableNode;
  if (atom.has_variables) with_variables_.push_back(h);
  atoms_.push_back(std::move(atom));
  by_type_[static_cast<std::size_t>(type)].push_back(h);
  it->second = h;
  return h;
}

void AtomSpace::canonicalize(AtomType type, std::vector<Handle>& outgoing) const {
  // An unordered link is the same link whatever the order it is written in.
  if (isUnordered(type)) std::sort(outgoing.begin(), outgoing.end());
  // One argument is written without a ListLink here, as OpenCog users may
  // write it with one: (EvaluationLink P (ListLink X)) is (EvaluationLink P X).
  if (type == AtomType::kEvaluationLink && outgoing.size() == 2 &&
      atoms_[outgoing[1].index()].type == AtomType::kListLink &&
      atoms_[outgoing[1].index()].outgoing.size() == 1) {
    outgoing[1] = atoms_[outgoing[1].index()].outgoing[0];
  }
}

bool AtomSpace::needsCanonical(AtomType type, std::span<const Handle> outgoing) const {
  return isUnordered(type) || (type == AtomType::kEvaluationLink && outgoing.size() == 2 &&
                               atoms_[outgoing[1].index()].type == AtomType::kListLink);
}

Handle AtomSpace::addLink(AtomType type, std::vector<Handle> outgoing) {
  if (agent::isNode(type)) throw std::invalid_argument("addLink needs a link type");
  for (Handle o : outgoing) {
    if (!o.valid() || o.index() >= atoms_.size()) {
      throw std::invalid_argument("addLink: invalid outgoing handle");
    }
  }
  canonicalize(type, outgoing);
  LinkKey key{type, std::move(outgoing)};
  if (auto it = links_.find(key); it != links_.end()) return it->second;
  const Handle h(static_cast<std::uint32_t>(atoms_.size()));
  Atom atom;
  atom.type = type;
  atom.outgoing = key.outgoing;
  for (Handle o : atom.outgoing) {
    atom.has_variables = atom.has_variables || atoms_[o.index()].has_variables;
    std::vector<Handle>& in = atoms_[o.index()].incoming;
    if (in.empty() || in.back() != h) in.push_back(h);
  }
  if (atom.has_variables) with_variables_.push_back(h);
  atoms_.push_back(std::move(atom));
  by_type_[static_cast<std::size_t>(type)].push_back(h);
  links_.emplace(std::move(key), h);
  return h;
}

void AtomSpace::setTruthValue(Handle h, const TruthValue& tv) {
  Atom& atom = atoms_.at(h.index());
  if (atom.has_variables && !tv.isUnknown()) {
    const auto at =
        std::lower_bound(with_variables_valued_.begin(), with_variables_valued_.end(), h);
    if (at == with_variables_valued_.end() || *at != h) with_variables_valued_.insert(at, h);
  }
  atom.tv = tv;
}

Handle AtomSpace::findNode(AtomType type, std::string_view name) const {
  auto it = nodes_.find(nodeKey(type, name));
  return it == nodes_.end() ? Handle() : it->second;
}

Handle AtomSpace::findLink(AtomType type, std::span<const Handle> outgoing) const {
  for (Handle o : outgoing) {
    if (!o.valid() || o.index() >= atoms_.size()) return Handle();
  }
  if (needsCanonical(type, outgoing)) {
    std::vector<Handle> canonical(outgoing.begin(), outgoing.end());
    canonicalize(type, canonical);
    auto it = links_.find(LinkKeyView(type, canonical));
    return it == links_.end() ? Handle() : it->second;
  }
  auto it = links_.find(LinkKeyView(type, outgoing));
  return it == links_.end() ? Handle() : it->second;
}

std::vector<Handle> AtomSpace::all() const {
  std::vector<Handle> out;
  out.reserve(atoms_.size());
  for (std::uint32_t i = 0; i < atoms_.size(); ++i) out.emplace_back(i);
  return out;
}

bool occursIn(const AtomSpace& space, Handle h, Handle node) {
  if (h == node) return true;
  if (space.isNode(h)) return false;
  const auto& out = space.outgoing(h);
  return std::any_of(out.begin(), out.end(), [&](Handle o) { return occursIn(space, o, node); });
}

}  // namespace fetchworld::agent
