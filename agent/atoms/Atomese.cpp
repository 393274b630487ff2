#include "agent/atoms/Atomese.h"

#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "common/ConfigReader.h"

namespace fetchworld::agent {
namespace {

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string tvText(const TruthValue& tv) {
  return "(stv " + number(tv.strength()) + " " + number(tv.confidence()) + ")";
}

namespace {

void write(const AtomSpace& space, Handle h, int indent, std::string& out) {
  const TruthValue& tv = space.truthValue(h);
  out += '(';
  out += typeName(space.type(h));
  if (space.isNode(h)) {
    out += ' ';
    out += quoted(space.name(h));
    if (!tv.isUnknown()) {
      out += ' ';
      out += tvText(tv);
    }
    out += ')';
    return;
  }
  if (!tv.isUnknown()) {
    out += ' ';
    out += tvText(tv);
  }
  for (Handle o : space.outgoing(h)) {
    if (indent >= 0) {
      out += '\n';
      out.append(static_cast<std::size_t>(indent + 2), ' ');
      write(space, o, indent + 2, out);
    } else {
      out += ' ';
      write(space, o, -1, out);
    }
  }
  out += ')';
}

class Parser {
 public:
  Parser(AtomSpace& space, const std::string& text, const std::string& source)
      : space_(space), text_(text), source_(source) {}

  std::vector<Handle> parseAll() {
    std::vector<Handle> top;
    while (true) {
      skipSpace();
      if (at_ >= text_.size()) return top;
      top.push_back(parseAtom());
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw AtomeseError(source_, line_, column_, what);
  }

  void advance() {
    if (text_[at_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++at_;
  }

  void skipSpace() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == ';') {
        while (at_ < text_.size() && text_[at_] != '\n') advance();
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        advance();
      } else {
        return;
      }
    }
  }

  void expect(char c) {
    skipSpace();
    if (at_ >= text_.size()) fail(std::string("expected '") + c + "', found the end of the text");
    if (text_[at_] != c) fail(std::string("expected '") + c + "', found '" + text_[at_] + "'");
    advance();
  }

  bool peek(char c) {
    skipSpace();
    return at_ < text_.size() && text_[at_] == c;
  }

  std::string symbol() {
    skipSpace();
    std::string s;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_])) &&
           text_[at_] != '(' && text_[at_] != ')' && text_[at_] != '"') {
      s += text_[at_];
      advance();
    }
    if (s.empty()) fail("expected a name");
    return s;
  }

  std::string string() {
    expect('"');
    std::string s;
    while (true) {
      if (at_ >= text_.size()) fail("unterminated string");
      char c = text_[at_];
      advance();
      if (c == '"') return s;
      if (c == '\\') {
        if (at_ >= text_.size()) fail("unterminated string");
        c = text_[at_];
        advance();
        if (c == 'n') c = '\n';
      }
      s += c;
    }
  }

  double numberValue() {
    skipSpace();
    const int line = line_, column = column_;
    const std::string s = symbol();
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      throw AtomeseError(source_, line, column, "expected a number, found '" + s + "'");
    }
    return v;
  }

  // After '(' of "(stv s c)".
  TruthValue truthValue() {
    skipSpace();
    const int line = line_, column = column_;
    const double s = numberValue();
    const double c = numberValue();
    if (!(s >= 0 && s <= 1 && c >= 0 && c <= 1)) {  // NaN fails too
      throw AtomeseError(source_, line, column, "stv strength and confidence must be in [0, 1]");
    }
    expect(')');
    return {s, c};
  }

  Handle parseAtom() {
    expect('(');
    const int line = line_, column = column_;
    // Deep nesting would exhaust the stack: no knowledge base needs it.
    if (depth_ >= kMaxDepth) {
      throw AtomeseError(source_, line, column,
                         "atoms nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    ++depth_;
    const Handle h = parseAtomBody(line, column);
    --depth_;
    return h;
  }

  Handle parseAtomBody(int line, int column) {
    const std::string name = symbol();
    if (name == "stv") fail("a truth value must be inside an atom");
    const auto type = typeFromName(name);
    if (!type) throw AtomeseError(source_, line, column, "unknown atom type '" + name + "'");
    std::optional<TruthValue> tv;
    Handle h;
    if (isNode(*type)) {
      const std::string node_name = string();
      if (peek('(')) {
        expect('(');
        if (symbol() != "stv") fail("expected (stv strength confidence) after a node's name");
        tv = truthValue();
      }
      expect(')');
      h = space_.addNode(*type, node_name);
    } else {
      std::vector<Handle> outgoing;
      while (!peek(')')) {
        if (at_ >= text_.size()) fail("expected ')', found the end of the text");
        // A truth value or an outgoing atom: look past the '('.
        const std::size_t save_at = at_;
        const int save_line = line_, save_column = column_;
        expect('(');
        skipSpace();
        if (text_.compare(at_, 3, "stv") == 0 &&
            (at_ + 3 >= text_.size() ||
             !std::isalnum(static_cast<unsigned char>(text_[at_ + 3])))) {
          symbol();
          if (tv) fail("a second truth value in one atom");
          tv = truthValue();
          continue;
        }
        at_ = save_at;
        line_ = save_line;
        column_ = save_column;
        outgoing.push_back(parseAtom());
      }
      expect(')');
      if (outgoing.empty()) {
        throw AtomeseError(source_, line, column, "a link needs at least one outgoing atom");
      }
      std::vector<AtomType> types;
      for (Handle o : outgoing) types.push_back(space_.type(o));
      if (auto error = formError(*type, types)) throw AtomeseError(source_, line, column, *error);
      h = space_.addLink(*type, std::move(outgoing));
    }
    if (tv) space_.setTruthValue(h, *tv);
    return h;
  }

  AtomSpace& space_;
  const std::string& text_;
  const std::string& source_;
  static constexpr int kMaxDepth = 1000;
  std::size_t at_ = 0;
  int depth_ = 0;
  int line_ = 1;
  int column_ = 1;
};

}  // namespace

std::string toAtomese(const AtomSpace& space, Handle h, int indent) {
  std::string out;
  if (indent > 0) out.append(static_cast<std::size_t>(indent), ' ');
  write(space, h, indent, out);
  return out;
}

void writeAtomese(const AtomSpace& space, std::ostream& out) {
  // An atom with no truth value anywhere in it says nothing (the chainer's
  // instantiations, the kind-level forms): not written.
  std::vector<signed char> says(space.size(), -1);  // -1 not yet known
  std::function<bool(Handle)> saysSomething = [&](Handle h) {
    signed char& known = says[h.index()];
    if (known < 0) {
      bool any = !space.truthValue(h).isUnknown();
      for (Handle o : space.outgoing(h)) any = any || saysSomething(o);
      known = any ? 1 : 0;
    }
    return known == 1;
  };
  std::string line;
  for (Handle h : space.all()) {
    if (!space.incoming(h).empty() || !saysSomething(h)) continue;
    line.clear();
    write(space, h, -1, line);
    out << line << '\n';
  }
}

std::vector<Handle> readAtomese(AtomSpace& space, const std::string& text,
                                const std::string& source) {
  return Parser(space, text, source).parseAll();
}

std::vector<Handle> loadAtomeseFile(AtomSpace& space, const std::string& path) {
  // (A directory, an unreadable or an oversized file: ConfigError, naming it.)
  return readAtomese(space, ConfigReader::readFile(path), path);
}

void saveAtomeseFile(const AtomSpace& space, const std::string& path) {
  std::ostringstream text;
  writeAtomese(space, text);
  const std::string bytes = text.str();
  const std::string temporary = path + ".tmp." + std::to_string(getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + temporary + ": " + std::strerror(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::remove(temporary.c_str());
      throw std::runtime_error("writing " + temporary + " failed: " + why);
    }
    written += static_cast<std::size_t>(n);
  }
  // On disk before the rename: a crash leaves the old file or the new one.
  ::fsync(fd);
  ::close(fd);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + why);
  }
}

}  // namespace fetchworld::agent
