#include "teacher/RewardJudge.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/WireGeometry.h"

namespace fetchworld::teacher {
namespace {

const wire::SeenAvatar* avatarNamed(const wire::Percept& p, const std::string& name) {
  for (const auto& a : p.avatars()) {
    if (a.name() == name) return &a;
  }
  return nullptr;
}

bool saysWord(const std::string& text, const std::string& word) {
  std::istringstream in(text);
  for (std::string w; in >> w;) {
    if (w == word) return true;
  }
  return false;
}

Eigen::Vector2d floor(const wire::Vec3& v) {
  return {v.x(), v.y()};
}

// Round objects are their circles; a box its rectangle; a cylinder the circle
// of its radius, however it lies (the percept gives its yaw, not its tilt).
Footprint objectFootprint(const wire::SeenObject& o) {
  const Eigen::Vector3d size = toEigen(o.size());
  if (o.shape() == "box") return Footprint::box(floor(o.position()), o.yaw(), size.x(), size.y());
  return Footprint::circle(floor(o.position()), std::min(size.x(), size.y()) / 2);
}

// Whether `name` was placed, or everything reset, in this frame.
bool placedNow(const wire::Percept& p, const std::string& name) {
  return std::any_of(p.events().begin(), p.events().end(), [&](const wire::WorldEvent& e) {
    return e.kind() == wire::WorldEvent::EPISODE_RESET ||
           (e.kind() == wire::WorldEvent::PLACED && e.object() == name);
  });
}

// Where a drop put the object: its footprint there.
Footprint droppedFootprint(const wire::WorldEvent& e, const wire::Percept& p) {
  for (const auto& o : p.objects()) {
    if (o.id() != e.object()) continue;
    Footprint f = objectFootprint(o);
    f.centre = floor(e.position());
    return f;
  }
  return Footprint::point(floor(e.position()));
}

// An avatar with what it carries before it: the teacher sees both.
Footprint avatarFootprint(const wire::SeenAvatar& a, const wire::Percept& p) {
  const Footprint body = Footprint::box(floor(a.position()), a.yaw(), a.size().x(), a.size().y());
  if (a.holding().empty()) return body;
  for (const auto& o : p.objects()) {
    if (o.id() != a.holding()) continue;
    const Eigen::Vector2d forward(std::cos(a.yaw()), std::sin(a.yaw()));
    const double ahead = (floor(o.position()) - body.centre).dot(forward) +
                         toEigen(o.size()).head<2>().maxCoeff() / 2;
    return body.extendedForward(ahead);
  }
  return body;
}

bool isDropStep(const Condition& c) {
  return c.kind == Condition::Kind::kDone && c.action == "drop" && !c.negated;
}

}  // namespace

RewardJudge::RewardJudge(const Curriculum& curriculum, std::string agent, std::string teacher)
    : curriculum_(curriculum), agent_(std::move(agent)), teacher_(std::move(teacher)) {}

void RewardJudge::start(const std::vector<RewardRule>& rules, double time, std::string cued,
                        std::string thrown, std::string said) {
  said_ = std::move(said);
  first_frame_ = true;
  rules_ = &rules;
  start_ = time;
  cued_ = std::move(cued);
  thrown_ = std::move(thrown);
  progress_.assign(rules.size(), Progress{});
  for (std::size_t r = 0; r < rules.size(); ++r) restart(progress_[r], rules[r].when, false);
  last_seen_.clear();
}

void RewardJudge::restart(Progress& g, const std::vector<Condition>& steps, bool keep_cue) const {
  const bool armed = g.armed;
  const double cue_at = g.cue_at;
  g = Progress{};
  g.since = start_;
  g.armed = armed;
  // A rule that begins with a word heard, sent back by what came after it,
  // still has the word: it is said once an episode.
  if (keep_cue && cue_at >= 0 && !steps.empty() && steps.front().kind == Condition::Kind::kHeard) {
    g.step = 1;
    g.since = cue_at;
    g.cue_at = cue_at;
  }
}

bool RewardJudge::matches(const wire::SeenObject& o, const Target& t) const {
  for (const std::string& name : t.attributes) {
    const Attribute& a = curriculum_.attributes.at(name);  // checked when parsed
    if (!a.shape.empty() && o.shape() != a.shape) return false;
    if (a.colour) {
      const Eigen::Vector3d c(o.colour().r(), o.colour().g(), o.colour().b());
      if ((c - *a.colour).norm() > a.colour_tolerance) return false;
    }
    const double extent = toEigen(o.size()).maxCoeff();
    if (extent < a.size_min || extent > a.size_max) return false;
  }
  return true;
}

std::vector<std::pair<std::string, Footprint>> RewardJudge::resolve(const Target& t,
                                                                    const wire::Percept& p,
                                                                    const Progress& g) const {
  std::vector<std::pair<std::string, Footprint>> out;
  auto named = [&](const std::string& name) {
    if (name.empty()) return;
    if (const auto* a = avatarNamed(p, name)) {
      out.emplace_back(name, avatarFootprint(*a, p));
      return;
    }
    for (const auto& o : p.objects()) {
      if (o.id() == name) {
        out.emplace_back(name, objectFootprint(o));
        return;
      }
    }
    if (auto it = curriculum_.places.find(name); it != curriculum_.places.end()) {
      out.emplace_back(name, Footprint::point(it->second));
    }
  };
  switch (t.kind) {
    case Target::Kind::kNamed:
      named(t.name);
      break;
    case Target::Kind::kAgent:
      named(agent_);
      break;
    case Target::Kind::kTeacher:
      named(teacher_);
      break;
    case Target::Kind::kCued:
      named(cued_);
      break;
    case Target::Kind::kThrown:
      named(thrown_);
      break;
    case Target::Kind::kAny:
      if (auto it = g.bound.find(t.text); it != g.bound.end()) {
        named(it->second);
        break;
      }
      for (const auto& o : p.objects()) {
        if (matches(o, t)) out.emplace_back(o.id(), objectFootprint(o));
      }
      break;
  }
  return out;
}

bool RewardJudge::holds(const Condition& c, const wire::Percept& p, Progress& g) const {
  const wire::SeenAvatar* agent = avatarNamed(p, agent_);
  if (!agent) return false;
  Progress trial = g;
  auto bind = [&](const Target& t, const std::string& name) {
    if (t.kind == Target::Kind::kAny) trial.bound[t.text] = name;
  };
  auto isTarget = [&](const Target& t, const std::string& name) {
    for (const auto& [n, at] : resolve(t, p, trial)) {
      if (n == name) return bind(t, name), true;
    }
    return false;
  };
  bool found = false;
  switch (c.kind) {
    case Condition::Kind::kHolding:
      found = !agent->holding().empty() && isTarget(c.targets[0], agent->holding());
      break;
    case Condition::Kind::kNear: {
      for (const auto& [na, a] : resolve(c.targets[0], p, trial)) {
        for (const auto& [nb, b] : resolve(c.targets[1], p, trial)) {
          if (found || na == nb || footprintGap(a, b) > curriculum_.near_radius) continue;
          bind(c.targets[0], na);
          bind(c.targets[1], nb);
          trial.has_place = true;
          trial.place = b;
          found = true;
        }
      }
      break;
    }
    case Condition::Kind::kDone:
      if (c.action == "goto") {
        // Having gone to T is being near it: the teacher judges what it sees.
        const Footprint self = avatarFootprint(*agent, p);
        for (const auto& [n, at] : resolve(c.targets[0], p, trial)) {
          if (found || n == agent_ || footprintGap(self, at) > curriculum_.near_radius) continue;
          bind(c.targets[0], n);
          trial.has_place = true;
          trial.place = at;
          found = true;
        }
      } else if (c.action == "lift" || c.action == "drop") {
        const auto kind = c.action == "lift" ? wire::WorldEvent::LIFTED : wire::WorldEvent::DROPPED;
        for (const auto& e : p.events()) {
          if (found || e.kind() != kind || e.actor() != agent_) continue;
          // A drop counts near the place the rule went to.
          if (c.action == "drop" && g.has_place &&
              footprintGap(droppedFootprint(e, p), g.place) > curriculum_.near_radius) {
            continue;
          }
          found = isTarget(c.targets[0], e.object());
        }
      } else {
        for (const auto& e : p.events()) {
          found = found || (e.kind() == wire::WorldEvent::ACTED && e.actor() == agent_ &&
                            e.text() == c.action);
        }
      }
      break;
    case Condition::Kind::kHeard:
      for (const auto& e : p.events()) {
        found = found || (e.kind() == wire::WorldEvent::SAID && saysWord(e.text(), c.word));
      }
      found = found || (first_frame_ && saysWord(said_, c.word));
      break;
    case Condition::Kind::kMoving:
      for (const auto& [n, at] : resolve(c.targets[0], p, trial)) {
        auto was = last_seen_.find(n);
        if (found || was == last_seen_.end() || !(p.time() > last_time_)) continue;
        // Put somewhere by the teacher (or a reset) is no motion of its own.
        if (placedNow(p, n)) continue;
        const double speed = (at.centre - was->second).norm() / (p.time() - last_time_);
        if (speed > curriculum_.moving_speed) {
          bind(c.targets[0], n);
          found = true;
        }
      }
      break;
    case Condition::Kind::kAll:
      found = std::all_of(c.parts.begin(), c.parts.end(),
                          [&](const Condition& part) { return holds(part, p, trial); });
      break;
  }
  if (found && !c.where.empty()) {
    // Done where the rule says: the agent near that place as it acted.
    const Footprint self = avatarFootprint(*agent, p);
    bool there = false;
    for (const auto& [n, at] : resolve(c.where[0], p, trial)) {
      if (there || n == agent_ || footprintGap(self, at) > curriculum_.near_radius) continue;
      bind(c.where[0], n);
      there = true;
    }
    found = there;
  }
  if (c.negated) return !found;
  if (found) g = std::move(trial);
  return found;
}

std::vector<std::size_t> RewardJudge::judge(const wire::Percept& p) {
  std::vector<std::size_t> fired;
  if (!rules_) return fired;
  const wire::SeenAvatar* agent = avatarNamed(p, agent_);
  for (std::size_t r = 0; r < rules_->size(); ++r) {
    const std::vector<Condition>& steps = (*rules_)[r].when;
    Progress& g = progress_[r];
    if (!g.armed) {
      // A state must end before it fires again; an event fires each time.
      const Condition& last = steps.back();
      Progress scratch = g;
      if (!last.isEvent() && holds(last, p, scratch)) continue;
      g.armed = true;
    }
    // What a holding step found must still be held until a later step drops
    // it: until a drop step passed, or this frame's drop is the next step.
    for (std::size_t i = 0; i < g.step && agent; ++i) {
      const Condition& s = steps[i];
      if (s.kind != Condition::Kind::kHolding || s.negated) continue;
      if (std::any_of(steps.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                      steps.begin() + static_cast<std::ptrdiff_t>(g.step), isDropStep)) {
        continue;
      }
      Progress scratch = g;
      if (holds(s, p, scratch)) continue;
      const Condition& next = steps[g.step];
      bool dropped = false;
      for (const auto& e : p.events()) {
        dropped = dropped || (e.kind() == wire::WorldEvent::DROPPED && e.actor() == agent_);
      }
      if (!(isDropStep(next) && dropped)) restart(g, steps, true);
      break;
    }
    while (g.step < steps.size()) {
      const Condition& s = steps[g.step];
      if (s.within > 0 && p.time() - g.since > s.within) {
        restart(g, steps, false);
        if (s.within > 0 && &s == &steps.front()) break;  // too late in this episode
        continue;
      }
      if (!holds(s, p, g)) {
        g.holding_since = -1;
        break;
      }
      if (s.for_seconds > 0) {
        // Held throughout: from the first frame it held, for that long.
        if (g.holding_since < 0) g.holding_since = p.time();
        if (p.time() - g.holding_since + 1e-9 < s.for_seconds) break;
        g.holding_since = -1;
      }
      if (g.step == 0 && s.kind == Condition::Kind::kHeard && !s.negated) g.cue_at = p.time();
      ++g.step;
      g.since = p.time();
    }
    if (g.step < steps.size()) continue;
    fired.push_back(r);
    restart(g, steps, false);
    g.armed = false;
  }
  remember(p);
  first_frame_ = false;
  return fired;
}

void RewardJudge::remember(const wire::Percept& p) {
  last_time_ = p.time();
  last_seen_.clear();
  for (const auto& a : p.avatars()) last_seen_[a.name()] = floor(a.position());
  for (const auto& o : p.objects()) last_seen_[o.id()] = floor(o.position());
}

}  // namespace fetchworld::teacher
