#include "teacher/Condition.h"

#include <algorithm>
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

double seconds(const std::string& keyword, const std::string& word) {
  std::size_t used = 0;
  double s = 0;
  try {
    s = std::stod(word, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != word.size() || !std::isfinite(s) || !(s > 0)) {
    throw std::invalid_argument("'" + keyword + "' takes a positive number of seconds, got '" +
                                word + "'");
  }
  return s;
}

std::string joined(const std::vector<std::string>& w) {
  std::string out;
  for (const auto& s : w) out += (out.empty() ? "" : " ") + s;
  return out;
}

}  // namespace

std::vector<const Target*> Condition::everyTarget() const {
  std::vector<const Target*> out;
  for (const Target& t : targets) out.push_back(&t);
  for (const Target& t : where) out.push_back(&t);
  for (const Condition& part : parts) {
    for (const Target* t : part.everyTarget()) out.push_back(t);
  }
  return out;
}

bool Condition::isEvent() const {
  return !negated && (kind == Kind::kHeard || (kind == Kind::kDone && action != "goto"));
}

Condition Condition::parse(const std::string& text) {
  static const char* kExpected =
      "expected '[not] holding T', 'near T T', 'moving T', 'done ACTION [T] [near P]', "
      "'heard WORD' or 'STEP and STEP', then optionally 'for SECONDS' and 'within SECONDS'";
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  Condition c;
  c.text = text;
  while (w.size() >= 2 && (w[w.size() - 2] == "within" || w[w.size() - 2] == "for")) {
    double& field = w[w.size() - 2] == "within" ? c.within : c.for_seconds;
    if (field > 0)
      throw std::invalid_argument("'" + w[w.size() - 2] + "' given twice in '" + text + "'");
    field = seconds(w[w.size() - 2], w.back());
    w.resize(w.size() - 2);
  }
  if (std::find(w.begin(), w.end(), "and") != w.end()) {
    c.kind = Kind::kAll;
    std::vector<std::string> part;
    auto take = [&] {
      if (part.empty())
        throw std::invalid_argument("'and' needs a step on each side, in '" + text + "'");
      Condition step = parse(joined(part));
      if (step.within > 0 || step.for_seconds > 0) {
        throw std::invalid_argument("'within' and 'for' apply to the whole of '" + text + "'");
      }
      if (step.isEvent()) {
        throw std::invalid_argument("'and' joins states, not events: '" + step.text + "'");
      }
      c.parts.push_back(std::move(step));
      part.clear();
    };
    for (const auto& word : w) {
      if (word == "and") {
        take();
      } else {
        part.push_back(word);
      }
    }
    take();
    return c;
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
  } else if (w.size() == 2 && w[0] == "moving") {
    c.kind = Kind::kMoving;
    c.targets = {parseTarget(w[1])};
  } else if (w.size() >= 4 && w[0] == "done" && w[w.size() - 2] == "near") {
    Condition done = parse(joined({w.begin(), w.end() - 2}));
    done.text = text;
    done.where = {parseTarget(w.back())};
    done.negated = c.negated;
    done.within = c.within;
    done.for_seconds = c.for_seconds;
    c = std::move(done);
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
