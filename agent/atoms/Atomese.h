#pragma once
// Atoms as Atomese s-expressions, the form OpenCog's Scheme shell prints:
//   (PredictiveImplicationLink (stv 0.8 0.0099)
//     (SequentialAndLink ...)
//     (EvaluationLink (PredicateNode "Reward")))
// A node's truth value follows its name, a link's comes before its outgoing
// atoms; an unknown truth value (confidence 0) is not written.

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "agent/atoms/AtomSpace.h"

namespace fetchworld::agent {

class AtomeseError : public std::runtime_error {
 public:
  AtomeseError(const std::string& source, int line, int column, const std::string& what)
      : std::runtime_error(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                           ": " + what),
        line_(line),
        column_(column) {}
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_, column_;
};

// "(stv s c)", each number the shortest text that reads back the same.
std::string tvText(const TruthValue& tv);

// One atom with its subatoms, on one line when `indent` < 0, else pretty-printed.
std::string toAtomese(const AtomSpace& space, Handle h, int indent = -1);

// Writes every atom that is no other atom's subatom (subatoms appear inside
// them) and has a truth value in it somewhere, one top-level expression per line.
void writeAtomese(const AtomSpace& space, std::ostream& out);

// Parses expressions into `space`, setting the truth values given; returns
// the top-level atoms in order. Throws AtomeseError naming source, line and column.
std::vector<Handle> readAtomese(AtomSpace& space, const std::string& text,
                                const std::string& source = "<atomese>");
// Throws std::runtime_error when the file cannot be read, AtomeseError when it does not parse.
std::vector<Handle> loadAtomeseFile(AtomSpace& space, const std::string& path);
// Writes to `path` through a temporary file and a rename, so that a crash
// never leaves a half-written file.
void saveAtomeseFile(const AtomSpace& space, const std::string& path);

}  // namespace fetchworld::agent
