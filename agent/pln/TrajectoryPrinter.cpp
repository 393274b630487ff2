#include "agent/pln/TrajectoryPrinter.h"

#include <functional>
#include <ostream>
#include <sstream>
#include <unordered_map>

namespace fetchworld::agent::pln {
namespace {

std::string joined(const AtomSpace& space, const std::vector<Handle>& atoms, std::size_t from = 0) {
  std::string out;
  for (std::size_t i = from; i < atoms.size(); ++i) {
    if (i > from) out += ", ";
    out += shorthand(space, atoms[i]);
  }
  return out;
}

std::string escapeDot(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string shorthand(const AtomSpace& space, Handle h) {
  if (space.isNode(h)) return space.name(h);
  const auto& out = space.outgoing(h);
  switch (space.type(h)) {
    case AtomType::kEvaluationLink:
      if (out.size() == 1) return shorthand(space, out[0]);
      if (out.size() == 2 && space.type(out[1]) == AtomType::kListLink) {
        return shorthand(space, out[0]) + "(" + joined(space, space.outgoing(out[1])) + ")";
      }
      return shorthand(space, out[0]) + " " + joined(space, out, 1);
    case AtomType::kExecutionLink: {
      std::string s = shorthand(space, out[0]);
      for (std::size_t i = 1; i < out.size(); ++i) {
        s +=
            " " + (space.type(out[i]) == AtomType::kListLink ? joined(space, space.outgoing(out[i]))
                                                             : shorthand(space, out[i]));
      }
      return s;
    }
    case AtomType::kListLink:
      return "(" + joined(space, out) + ")";
    case AtomType::kSequentialAndLink:
      return "SeqAnd(" + joined(space, out) + ")";
    case AtomType::kSimultaneousAndLink:
      return "SimAnd(" + joined(space, out) + ")";
    case AtomType::kAndLink:
      return "And(" + joined(space, out) + ")";
    case AtomType::kOrLink:
      return "Or(" + joined(space, out) + ")";
    case AtomType::kNotLink:
      return "Not(" + joined(space, out) + ")";
    case AtomType::kImplicationLink:
      return "Imp(" + joined(space, out) + ")";
    case AtomType::kPredictiveImplicationLink:
      return "PredImp(" + joined(space, out) + ")";
    default:
      return std::string(typeName(space.type(h))) + "(" + joined(space, out) + ")";
  }
}

void writeTrajectory(const AtomSpace& space, const ProofTree& proof, std::ostream& out) {
  if (!proof.found) {
    out << "(no proof)\n";
    return;
  }
  std::unordered_map<std::size_t, int> written;  // node -> reference number
  int next_ref = 1;
  std::function<void(std::size_t, int)> write = [&](std::size_t i, int depth) {
    const ProofNode& n = proof.nodes[i];
    out << std::string(static_cast<std::size_t>(depth) * 2, ' ') << shorthand(space, n.atom) << " "
        << n.tv.toString();
    if (auto it = written.find(i); it != written.end()) {
      out << " (as [" << it->second << "] above)\n";
      return;
    }
    if (n.premises.empty()) {
      out << " (" << ruleName(n.rule) << ")\n";
      return;
    }
    const int ref = next_ref++;
    written[i] = ref;
    out << " [" << ref << "] by " << ruleName(n.rule) << " from\n";
    for (std::size_t p : n.premises) write(p, depth + 1);
  };
  write(proof.root, 0);
}

std::string trajectoryText(const AtomSpace& space, const ProofTree& proof) {
  std::ostringstream s;
  writeTrajectory(space, proof, s);
  return s.str();
}

void writeTrajectoryDot(const AtomSpace& space, const ProofTree& proof, std::ostream& out) {
  out << "digraph inference {\n  rankdir=BT;\n  node [shape=box, fontname=\"monospace\"];\n";
  for (std::size_t i : proof.reachable()) {
    const ProofNode& n = proof.nodes[i];
    out << "  n" << i << " [label=\"" << escapeDot(shorthand(space, n.atom)) << "\\n"
        << escapeDot(n.tv.toString()) << "\\n"
        << escapeDot(ruleName(n.rule)) << "\"];\n";
    for (std::size_t p : n.premises) out << "  n" << p << " -> n" << i << ";\n";
  }
  out << "}\n";
}

}  // namespace fetchworld::agent::pln
