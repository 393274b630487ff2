#include "teacher/TeacherBot.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include <Eigen/Core>

#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::teacher {
namespace {
// A hiding the agent is to watch waits until it faces the place: within this
// angle of its heading (radians), well inside any field of view; but not
// longer than this (seconds), so that an agent that never looks does not stop
// the episode.
constexpr double kWatchAngle = 0.8;
constexpr double kWatchWait = 5.0;

wire::Command waitCommand() {
  wire::Command w;
  w.mutable_wait();
  return w;
}
}  // namespace

nlohmann::json EpisodeRecord::toJson() const {
  return {{"episode", episode},
          {"stage", stage},
          {"reward", reward},
          {"punishments", punishments},
          {"cue", cue},
          {"success", success},
          {"sim_time_to_return", success ? nlohmann::json(seconds) : nlohmann::json(nullptr)},
          {"sim_seconds", seconds},
          {"agent_commands", agent_commands}};
}

TeacherBot::TeacherBot(Curriculum curriculum, std::string self, std::string agent)
    : curriculum_(std::move(curriculum)),
      self_(std::move(self)),
      agent_(std::move(agent)),
      rng_(curriculum_.seed),
      judge_(curriculum_, agent_, self_) {}

double TeacherBot::uniform(double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng_);
}

std::size_t TeacherBot::index(std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
}

void TeacherBot::planSetup(const wire::Percept& p) {
  const Setup& s = stage().setup;
  script_.clear();
  setup_at_ = p.time();
  auto place = [](const std::string& what, const Eigen::Vector3d& at) {
    wire::Command c;
    c.mutable_place()->set_object(what);
    setVec3(c.mutable_place()->mutable_position(), at);
    return c;
  };
  auto pick = [&](const std::vector<std::string>& names) {
    return names.size() == 1 ? names[0] : names[index(names.size())];
  };
  auto inRegion = [&](const Region& r, double z) {
    return Eigen::Vector3d(uniform(r.low.x(), r.high.x()), uniform(r.low.y(), r.high.y()), z);
  };
  const wire::SeenAvatar* agent = nullptr;
  for (const auto& a : p.avatars()) {
    if (a.name() == agent_) agent = &a;
  }
  auto seen = [&](const std::string& name) -> const wire::SeenObject* {
    for (const auto& o : p.objects()) {
      if (o.id() == name) return &o;
    }
    return nullptr;
  };
  // When each kind of action begins (seconds after the set-up began): by
  // default the teacher moves first, objects are thrown a frame later, and the
  // cue is said with the last throw (or once a hiding is done); an order of
  // the curriculum's sets them, with its waits.
  double teacher_from = 0, place_from = 0, throw_from = s.teacher_region ? 0.1 : 0.0;
  std::optional<double> say_from;
  double elapsed = 0;
  for (const SetupStep& o : s.order) {
    switch (o.kind) {
      case SetupStep::Kind::kTeacher:
        teacher_from = elapsed;
        break;
      case SetupStep::Kind::kPlace:
        place_from = elapsed;
        break;
      case SetupStep::Kind::kThrow:
        throw_from = elapsed;
        break;
      case SetupStep::Kind::kSay:
        say_from = elapsed;
        break;
      case SetupStep::Kind::kWait:
        elapsed += o.seconds;
        break;
    }
  }
  Eigen::Vector3d teacher_at = toEigen(p.self().position());
  double teacher_yaw = p.self().yaw();
  if (s.teacher_region) {
    // Somewhere in the region, facing the room's centre; a few tries in case it is occupied.
    Scripted step;
    for (int i = 0; i < 8; ++i) {
      Eigen::Vector3d at = inRegion(*s.teacher_region, teacher_at.z());
      wire::Command c = place(self_, at);
      c.mutable_place()->set_yaw(std::atan2(-at.y(), -at.x()));
      if (i == 0) {
        step.command = c;
        teacher_at = at;
        teacher_yaw = c.place().yaw();
      } else {
        step.alternatives.push_back(c);
      }
    }
    step.at = teacher_from;
    script_.push_back(std::move(step));
  }
  double hidden_at = 0;
  for (const Placement& pl : s.placements) {
    const std::string name = pick(pl.objects);
    const wire::SeenObject* o = seen(name);
    const double z = o ? toEigen(o->size()).z() / 2 + 0.005 : 0.15;
    const double half = o ? toEigen(o->size()).head<2>().maxCoeff() / 2 : 0.1;
    Scripted step;
    step.at = place_from;
    if (pl.region) {
      for (int i = 0; i < 12; ++i) {
        wire::Command c = place(name, inRegion(*pl.region, z));
        if (i == 0)
          step.command = c;
        else
          step.alternatives.push_back(c);
      }
      script_.push_back(std::move(step));
      continue;
    }
    const std::string hider_name = pick(pl.behind);
    const wire::SeenObject* hider = seen(hider_name);
    if (!hider || !agent) {
      FW_LOG(kWarn, "teacher") << "cannot hide " << name << " behind '" << hider_name
                               << "': no such object in view";
      continue;
    }
    const Eigen::Vector3d h = toEigen(hider->position());
    Eigen::Vector3d away = h - toEigen(agent->position());
    away.z() = 0;
    away = away.norm() > 1e-6 ? away.normalized() : Eigen::Vector3d::UnitX();
    const double hider_half = toEigen(hider->size()).head<2>().maxCoeff() / 2;
    Eigen::Vector3d behind = h + away * (hider_half + half + 0.15);
    behind.z() = z;
    if (pl.seen) {
      // First in view, between the agent and the hider; then behind it.
      Eigen::Vector3d shown = h - away * (hider_half + half + 0.6);
      shown.z() = z;
      Scripted show;
      show.at = place_from;
      show.command = place(name, shown);
      script_.push_back(std::move(show));
      step.at = place_from + s.show_seconds;
      step.watched = h;
      hidden_at = std::max(hidden_at, step.at);
    }
    step.command = place(name, behind);
    script_.push_back(std::move(step));
  }
  // Throws a frame apart, after the teacher has moved.
  std::vector<std::string> throws;
  if (s.throw_all) {
    throws = s.throw_objects;
  } else if (!s.throw_objects.empty()) {
    throws = {pick(s.throw_objects)};
  }
  thrown_ = throws.empty() ? "" : throws.front();
  double at = throw_from;
  for (const std::string& name : throws) {
    const double aim = s.aim_at_centre ? std::atan2(-teacher_at.y(), -teacher_at.x()) : teacher_yaw;
    const double a = aim + uniform(-s.yaw_spread, s.yaw_spread);
    Scripted step;
    step.at = at;
    step.command.mutable_throw_()->set_object(name);
    setVec3(step.command.mutable_throw_()->mutable_direction(),
            Eigen::Vector3d(std::cos(a), std::sin(a), s.elevation));
    step.command.mutable_throw_()->set_speed(uniform(s.speed_min, s.speed_max));
    script_.push_back(std::move(step));
    at += 0.1;
  }
  cue_.clear();
  cued_.clear();
  cue_said_ = false;
  if (!s.cues.empty()) {
    const Cue& cue = s.cues[nextCue(s)];
    cue_ = cue.say;
    cued_ = cue.target;
    Scripted say;
    say.at = say_from ? *say_from : std::max(hidden_at, at - 0.1);
    say.command.mutable_say()->set_text(cue.say);
    script_.push_back(std::move(say));
  }
  std::stable_sort(script_.begin(), script_.end(),
                   [](const Scripted& a, const Scripted& b) { return a.at < b.at; });
}

std::size_t TeacherBot::nextCue(const Setup& s) {
  if (s.cues.size() == 1) return 0;
  if (!s.balanced_cues) return index(s.cues.size());
  // Each cue once a round, in a new order each round.
  if (cue_round_.empty() || cue_round_stage_ != stage_index_) {
    cue_round_.resize(s.cues.size());
    std::iota(cue_round_.begin(), cue_round_.end(), std::size_t{0});
    for (std::size_t i = cue_round_.size() - 1; i > 0; --i)
      std::swap(cue_round_[i], cue_round_[index(i + 1)]);
    cue_round_stage_ = stage_index_;
  }
  const std::size_t next = cue_round_.back();
  cue_round_.pop_back();
  return next;
}

void TeacherBot::runScript(const wire::Percept& p, Client& client) {
  const double elapsed = p.time() - setup_at_ + 1e-9;
  const bool said_before = cue_said_;
  while (!script_.empty() && script_.front().at <= elapsed) {
    const Scripted& front = script_.front();
    if (front.watched && elapsed < front.at + kWatchWait && !agentFaces(p, *front.watched)) break;
    Scripted step = std::move(script_.front());
    script_.erase(script_.begin());
    cue_said_ = cue_said_ || step.command.has_say();
    step.command.set_more(true);
    auto reply = client.awaitReply(client.send(step.command));
    for (auto& other : step.alternatives) {
      if (reply.accepted()) break;
      other.set_more(true);
      reply = client.awaitReply(client.send(other));
    }
    if (!reply.accepted()) {
      FW_LOG(kWarn, "teacher") << "set-up command refused: " << reply.reason();
    }
  }
  if (!script_.empty()) return;
  thrown_at_ = p.time();
  episode_reward_ = 0;
  agent_commands_ = 0;
  punishments_ = 0;
  // A cue said before this frame was heard before the judging began: it
  // counts as heard at its start. (One said now is heard in the next frame.)
  judge_.start(stage().rewards, p.time(), cued_, thrown_, said_before ? cue_ : "");
  state_ = State::kWatching;
}

bool TeacherBot::agentFaces(const wire::Percept& p, const Eigen::Vector3d& point) const {
  for (const auto& a : p.avatars()) {
    if (a.name() != agent_) continue;
    const Eigen::Vector3d to = point - toEigen(a.position());
    const double bearing = std::atan2(to.y(), to.x());
    return std::abs(std::remainder(bearing - a.yaw(), 2 * M_PI)) <= kWatchAngle;
  }
  return true;  // no agent in view: nobody to wait for
}

bool TeacherBot::metOver(int successes, int window, bool per_cue) const {
  if (stage_episodes_ < window) return false;
  int n = 0;
  std::map<std::string, std::pair<int, int>> by_cue;  // successes, episodes
  for (int i = 0; i < window; ++i) {
    const EpisodeRecord& e = episodes_[episodes_.size() - 1 - static_cast<std::size_t>(i)];
    n += e.success;
    by_cue[e.cue].first += e.success;
    ++by_cue[e.cue].second;
  }
  if (n < successes) return false;
  if (!per_cue) return true;
  // Each cue's own episodes at the criterion's rate: not all met on one cue by luck.
  return std::all_of(by_cue.begin(), by_cue.end(), [&](const auto& c) {
    return c.second.first * window >= successes * c.second.second;
  });
}

void TeacherBot::endEpisode(bool success, double now) {
  EpisodeRecord r;
  r.episode = static_cast<int>(episodes_.size()) + 1;
  r.stage = stage().name;
  r.reward = episode_reward_;
  r.punishments = punishments_;
  r.cue = cue_;
  r.success = success;
  r.seconds = now - thrown_at_;
  r.agent_commands = agent_commands_;
  episodes_.push_back(r);
  ++stage_episodes_;
  const bool last = stage_index_ + 1 == curriculum_.stages.size();
  // The criterion: in the last stage, enough successes among the latest episodes.
  if (last && !criterion_met_ &&
      metOver(curriculum_.criterion.successes, curriculum_.criterion.of_last,
              curriculum_.criterion.per_cue)) {
    criterion_met_ = true;
    episodes_to_criterion_ = r.episode;
    if (stop_at_criterion_) finished_ = true;
  }
  const bool done = stage_episodes_ >= stage().episodes ||
                    (stage().until && metOver(stage().until->successes, stage().until->of_last,
                                              stage().until->per_cue));
  if (done) {
    if (!last) {
      ++stage_index_;
      stage_episodes_ = 0;
      FW_LOG(kInfo, "teacher") << "now " << stage().name << ": " << stage().implication;
    } else {
      finished_ = true;
    }
  }
  // The objects are taken back at once: an agent that repeats what was just
  // rewarded, with no throw, would learn that it is rewarded only sometimes.
  state_ = State::kPause;
  pause_until_ = now;
}

std::optional<EpisodeRecord> TeacherBot::onPercept(const wire::Percept& p, Client& client) {
  const double now = p.time();
  if (!names_checked_) {
    // A misspelt name would never be rewarded: refuse it before the first episode.
    std::set<std::string> known;
    for (const auto& o : p.objects()) known.insert(o.id());
    for (const auto& a : p.avatars()) known.insert(a.name());
    curriculum_.checkNames(known);
    names_checked_ = true;
  }
  std::optional<EpisodeRecord> ended;
  switch (state_) {
    case State::kPause:
      if (now < pause_until_ || ended_told_) break;
      state_ = State::kReset;
      [[fallthrough]];
    case State::kReset: {
      wire::Command reset;
      reset.mutable_reset_episode()->set_timed_out(timed_out_);
      reset.mutable_reset_episode()->set_last(finished_);
      timed_out_ = false;
      client.send(reset);
      if (finished_) {
        ended_told_ = true;
        state_ = State::kPause;
      } else {
        state_ = State::kSetup;
      }
      return ended;
    }
    case State::kSetup:
      planSetup(p);
      state_ = State::kScript;
      [[fallthrough]];
    case State::kScript:
      runScript(p, client);
      break;
    case State::kWatching: {
      for (const auto& e : p.events()) {
        agent_commands_ += e.kind() == wire::WorldEvent::ACTED && e.actor() == agent_;
      }
      bool ends = false, success = false;
      for (std::size_t i : judge_.judge(p)) {
        const RewardRule& rule = stage().rewards[i];
        if (rule.value != 0) {
          wire::Command reward;
          reward.mutable_reward()->set_agent(agent_);
          reward.mutable_reward()->set_value(rule.value);
          reward.set_more(true);
          client.send(reward);
          ++rewards_given_;
        }
        episode_reward_ += rule.value;
        punishments_ += rule.value < 0;
        if (rule.ends_episode && !ends) {
          ends = true;
          success = rule.value > 0;
        }
      }
      if (ends) {
        endEpisode(success && punishments_ == 0, now);
        ended = episodes_.back();
      } else if (now - thrown_at_ > curriculum_.episode_timeout) {
        timed_out_ = true;  // (told with the reset that ends it)
        endEpisode(false, now);
        ended = episodes_.back();
      }
      break;
    }
  }
  client.send(waitCommand());
  return ended;
}

nlohmann::json TeacherBot::summary(double sim_seconds, double wall_seconds) const {
  int last10 = 0, counted = 0;
  for (auto it = episodes_.rbegin(); it != episodes_.rend() && counted < 10; ++it, ++counted) {
    last10 += it->success;
  }
  return {{"criterion_met", criterion_met_},
          {"floor", curriculum_.floor()},
          {"episodes_to_criterion",
           criterion_met_ ? nlohmann::json(episodes_to_criterion_) : nlohmann::json(nullptr)},
          {"episodes", episodes_.size()},
          {"success_rate_last10", counted ? static_cast<double>(last10) / counted : 0.0},
          {"sim_seconds", sim_seconds},
          {"wall_seconds", wall_seconds}};
}

std::string TeacherBot::progressLine() const {
  std::ostringstream s;
  int successes = 0;
  for (const auto& e : episodes_) successes += e.success;
  s << (episodes_.empty() ? stage().name : episodes_.back().stage) << ", episode "
    << episodes_.size() << ": " << successes << " successes";
  if (!episodes_.empty()) {
    s << " (last: " << (episodes_.back().success ? "success" : "timeout") << " in "
      << episodes_.back().seconds << " s)";
  }
  return s.str();
}

std::string TeacherBot::progressInWords() const {
  const bool last = stage_index_ + 1 == curriculum_.stages.size();
  const Criterion& c = last || !stage().until ? curriculum_.criterion : *stage().until;
  const int window = std::min(c.of_last, stage_episodes_);
  int recent = 0;
  for (int i = 0; i < window; ++i) recent += episodes_[episodes_.size() - 1 - i].success;
  std::ostringstream s;
  s << "stage " << stage_index_ + 1 << " of " << curriculum_.stages.size() << " (" << stage().name
    << "), episode " << episodes_.size() << ": " << recent << " of the last " << window << " met; "
    << (last ? "criterion " : "next stage at ") << c.successes << " of " << c.of_last;
  if (criterion_met_) s << ", met at episode " << episodes_to_criterion_;
  return s.str();
}

wire::Mind TeacherBot::publicMind() const {
  wire::Mind mind;
  mind.set_summary(progressInWords());
  int successes = 0;
  for (const auto& e : episodes_) successes += e.success;
  auto& counters = *mind.mutable_counters();
  counters["episode"] = static_cast<double>(episodes_.size());
  counters["stage"] = static_cast<double>(stage_index_ + 1);
  counters["stages"] = static_cast<double>(curriculum_.stages.size());
  counters["stage_episodes"] = stage_episodes_;
  counters["successes"] = successes;
  counters["rewards"] = rewards_given_;
  counters["criterion_met"] = criterion_met_ ? 1 : 0;
  return mind;
}

}  // namespace fetchworld::teacher
