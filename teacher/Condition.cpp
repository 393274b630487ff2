#include "teacher/Condition.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fetchworld::teacher {
namespace {

Target parseTarget(const std::string& word) {
  Target t;
  t.text = word;
  if (word == "agent") {
    t.kind = Target::Kind::kAgent;
  } else if (word == "teacher") {
    t.kind = Target::Kind::kTeacher;
  } else if (word == "cued") {
    t.kind = Target::Kind::kCued;
  } else if (word == "thrown") {
    t.kind = Target::Kind::kThrown;
  } else if (word.rfind("any(", 0) == 0) {
    if (word.back() != ')')
      throw std::invalid_argument("expected any(ATTRIBUTE,...), got '" + word + "'");
    t.kind = Target::Kind::kAny;
    std::istringstream in(word.substr(4, word.size() - 5));
    for (std::string a; std::getline(in, a, ',');) {
      if (a.empty()) throw std::invalid_argument("an empty attribute in '" + word + "'");
      t.attributes.push_back(a);
    }
    if (t.attributes.empty()) throw std::invalid_argument("any() names no attribute");
  } else {
    t.name = word;
  }
  return t;
}

}  // namespace

Condition Condition::parse(const std::string& text) {
  static const char* kExpected =
      "expected '[not] holding T', 'near T T', 'done ACTION [T]' or 'heard WORD', then "
      "optionally 'within SECONDS'";
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  Condition c;
  c.text = text;
  if (w.size() >= 2 && w[w.size() - 2] == "within") {
    std::size_t used = 0;
    double seconds = 0;
    try {
      seconds = std::stod(w.back(), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w.back().size() || !std::isfinite(seconds) || !(seconds > 0)) {
      throw std::invalid_argument("'within' takes a positive number of seconds, got '" + w.back() +
                                  "'");
    }
    c.within = seconds;
    w.resize(w.size() - 2);
  }
  if (!w.empty() && w[0] == "not") {
    c.negated = true;
    w.erase(w.begin());
  }
  if (w.size() == 2 && w[0] == "holding") {
    c.kind = Kind::kHolding;
    c.targets = {parseTarget(w[1])};
  } else if (w.size() == 3 && w[0] == "near") {
    c.kind = Kind::kNear;
    c.targets = {parseTarget(w[1]), parseTarget(w[2])};
  } else if ((w.size() == 2 || w.size() == 3) && w[0] == "done") {
    c.kind = Kind::kDone;
    c.action = w[1];
    if (w.size() == 3) c.targets = {parseTarget(w[2])};
    if ((c.action == "goto" || c.action == "lift" || c.action == "drop") && c.targets.empty()) {
      throw std::invalid_argument("'done " + c.action + "' needs what it was done to");
    }
  } else if (w.size() == 2 && w[0] == "heard") {
    c.kind = Kind::kHeard;
    c.word = w[1];
  } else {
    throw std::invalid_argument(std::string(kExpected) + ", got '" + text + "'");
  }
  return c;
}

}  // namespace fetchworld::teacher
