#include "teacher/TeacherBot.h"

#include <cmath>
#include <sstream>

#include <Eigen/Core>

#include "common/Log.h"
#include "common/WireGeometry.h"

namespace fetchworld::teacher {
namespace {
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
          {"success", success},
          {"sim_time_to_return", success ? nlohmann::json(seconds) : nlohmann::json(nullptr)},
          {"sim_seconds", seconds},
          {"agent_commands", agent_commands}};
}

TeacherBot::TeacherBot(Curriculum curriculum, std::string self, std::string agent)
    : curriculum_(std::move(curriculum)),
      self_(std::move(self)),
      agent_(std::move(agent)),
      rng_(curriculum_.seed) {}

bool TeacherBot::judge(const wire::Percept& p) {
  const wire::SeenAvatar* agent = nullptr;
  for (const auto& a : p.avatars()) {
    if (a.name() == agent_) agent = &a;
  }
  if (!agent) return false;
  auto positionOf = [&](const std::string& name, Eigen::Vector3d& out) {
    for (const auto& a : p.avatars()) {
      if (a.name() == name) return out = toEigen(a.position()), true;
    }
    for (const auto& o : p.objects()) {
      if (o.id() == name) return out = toEigen(o.position()), true;
    }
    return false;
  };
  const auto& seq = stage().sequence;
  // Holding steps already seen must still hold, unless the object was dropped
  // as the sequence asks.
  for (std::size_t i = 0; i < progress_; ++i) {
    if (seq[i].kind != StageStep::Kind::kHolding || agent->holding() == seq[i].target) continue;
    const bool dropping_it = progress_ < seq.size() &&
                             seq[progress_].kind == StageStep::Kind::kDoneDrop &&
                             seq[progress_].target == seq[i].target;
    if (!dropping_it) progress_ = 0;
  }
  while (progress_ < seq.size()) {
    const StageStep& step = seq[progress_];
    bool done = false;
    switch (step.kind) {
      case StageStep::Kind::kHolding:
        done = agent->holding() == step.target;
        break;
      case StageStep::Kind::kDoneGoto: {
        Eigen::Vector3d at;
        if (positionOf(step.target, at) &&
            (toEigen(agent->position()) - at).head<2>().norm() <= curriculum_.near_radius) {
          done = true;
          last_goto_ = at;
        }
        break;
      }
      case StageStep::Kind::kDoneLift:
      case StageStep::Kind::kDoneDrop: {
        const auto kind = step.kind == StageStep::Kind::kDoneLift ? wire::WorldEvent::LIFTED
                                                                  : wire::WorldEvent::DROPPED;
        for (const auto& e : p.events()) {
          if (e.kind() != kind || e.actor() != agent_ || e.object() != step.target) continue;
          // A drop counts near the place the sequence went to.
          const bool placed =
              step.kind == StageStep::Kind::kDoneLift || progress_ == 0 ||
              (toEigen(e.position()) - last_goto_).head<2>().norm() <= curriculum_.near_radius;
          done = done || placed;
        }
        if (!done && step.kind == StageStep::Kind::kDoneDrop && agent->holding() != step.target) {
          progress_ = 0;  // dropped somewhere else
          return false;
        }
        break;
      }
    }
    if (!done) return false;
    ++progress_;
  }
  return true;
}

void TeacherBot::endEpisode(bool success, double now) {
  EpisodeRecord r;
  r.episode = static_cast<int>(episodes_.size()) + 1;
  r.stage = stage().name;
  r.reward = episode_reward_;
  r.success = success;
  r.seconds = now - thrown_at_;
  r.agent_commands = agent_commands_;
  episodes_.push_back(r);
  ++stage_episodes_;
  // The criterion: in the last stage, enough successes among the latest episodes.
  if (stage_index_ + 1 == curriculum_.stages.size() &&
      stage_episodes_ >= curriculum_.criterion_window) {
    int successes = 0;
    for (int i = 0; i < curriculum_.criterion_window; ++i) {
      successes += episodes_[episodes_.size() - 1 - static_cast<std::size_t>(i)].success;
    }
    if (successes >= curriculum_.criterion_successes) {
      criterion_met_ = true;
      episodes_to_criterion_ = r.episode;
      finished_ = true;
    }
  }
  if (stage_episodes_ >= stage().episodes) {
    if (stage_index_ + 1 < curriculum_.stages.size()) {
      ++stage_index_;
      stage_episodes_ = 0;
      FW_LOG(kInfo, "teacher") << "now " << stage().name << ": " << stage().implication;
    } else {
      finished_ = true;
    }
  }
  // The ball is taken back at once: an agent that repeats what was just
  // rewarded, with no throw, would learn that it is rewarded only sometimes.
  state_ = State::kPause;
  pause_until_ = now;
}

std::optional<EpisodeRecord> TeacherBot::onPercept(const wire::Percept& p, Client& client) {
  const double now = p.time();
  std::optional<EpisodeRecord> ended;
  switch (state_) {
    case State::kPause:
      if (now < pause_until_ || finished_) break;
      state_ = State::kReset;
      [[fallthrough]];
    case State::kReset: {
      wire::Command reset;
      reset.mutable_reset_episode();
      client.send(reset);
      state_ = State::kThrow;
      return ended;
    }
    case State::kThrow: {
      std::uniform_real_distribution<double> yaw(-curriculum_.yaw_spread, curriculum_.yaw_spread);
      std::uniform_real_distribution<double> speed(curriculum_.speed_min, curriculum_.speed_max);
      const double a = p.self().yaw() + yaw(rng_);
      wire::Command toss;
      toss.mutable_throw_()->set_object(curriculum_.object);
      toss.mutable_throw_()->mutable_direction()->set_x(std::cos(a));
      toss.mutable_throw_()->mutable_direction()->set_y(std::sin(a));
      toss.mutable_throw_()->mutable_direction()->set_z(curriculum_.elevation);
      toss.mutable_throw_()->set_speed(speed(rng_));
      toss.set_more(true);
      const auto reply = client.awaitReply(client.send(toss));
      if (!reply.accepted()) {
        FW_LOG(kWarn, "teacher") << "throw refused: " << reply.reason();
        state_ = State::kReset;
        break;
      }
      wire::Command say;
      say.mutable_say()->set_text(curriculum_.cue);
      client.send(say);
      thrown_at_ = now;
      episode_reward_ = 0;
      agent_commands_ = 0;
      progress_ = 0;
      state_ = State::kWatching;
      return ended;
    }
    case State::kWatching: {
      for (const auto& e : p.events()) {
        agent_commands_ += e.kind() == wire::WorldEvent::ACTED && e.actor() == agent_;
      }
      if (judge(p)) {
        wire::Command reward;
        reward.mutable_reward()->set_agent(agent_);
        reward.mutable_reward()->set_value(stage().reward);
        reward.set_more(true);
        client.send(reward);
        episode_reward_ += stage().reward;
        endEpisode(true, now);
        ended = episodes_.back();
      } else if (now - thrown_at_ > curriculum_.episode_timeout) {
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

}  // namespace fetchworld::teacher
