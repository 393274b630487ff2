#include "teacher/ScriptedTeacher.h"

#include <cmath>

#include <Eigen/Core>

#include "common/Log.h"

namespace fetchworld::teacher {

ScriptedTeacher::ScriptedTeacher(ScriptedTeacherOptions options)
    : options_(std::move(options)), rng_(options_.seed) {}

void ScriptedTeacher::reward(double value, Client& client) {
  wire::Command c;
  c.mutable_reward()->set_agent(options_.agent);
  c.mutable_reward()->set_value(value);
  c.set_more(true);
  client.send(c);
  episode_reward_ += value;
}

void ScriptedTeacher::endEpisode(bool success, double now) {
  EpisodeResult r;
  r.episode = static_cast<int>(results_.size()) + 1;
  r.success = success;
  r.seconds = now - thrown_at_;
  r.reward = episode_reward_;
  results_.push_back(r);
  FW_LOG(kInfo, "teacher") << "episode " << r.episode << ": "
                           << (success ? "returned" : "timed out") << " after " << r.seconds
                           << " simulated s, reward " << r.reward;
  state_ = State::kPause;
  pause_until_ = now + 1.0;
}

void ScriptedTeacher::onPercept(const wire::Percept& p, Client& client) {
  const double now = p.time();
  const Eigen::Vector3d me(p.self().position().x(), p.self().position().y(), 0);
  switch (state_) {
    case State::kPause:
      if (now < pause_until_ || finished()) break;
      state_ = State::kReset;
      [[fallthrough]];
    case State::kReset: {
      wire::Command reset;
      reset.mutable_reset_episode();
      client.send(reset);
      state_ = State::kThrow;
      return;
    }
    case State::kThrow: {
      std::uniform_real_distribution<double> yaw(-options_.yaw_spread, options_.yaw_spread);
      std::uniform_real_distribution<double> speed(options_.speed_min, options_.speed_max);
      const double a = p.self().yaw() + yaw(rng_);
      wire::Command toss;
      toss.mutable_throw_()->set_object(options_.object);
      toss.mutable_throw_()->mutable_direction()->set_x(std::cos(a));
      toss.mutable_throw_()->mutable_direction()->set_y(std::sin(a));
      toss.mutable_throw_()->mutable_direction()->set_z(options_.elevation);
      toss.mutable_throw_()->set_speed(speed(rng_));
      toss.set_more(true);
      const auto reply = client.awaitReply(client.send(toss));
      if (!reply.accepted()) {
        FW_LOG(kWarn, "teacher") << "throw refused: " << reply.reason();
        state_ = State::kReset;
        break;
      }
      wire::Command say;
      say.mutable_say()->set_text(options_.cue);
      client.send(say);
      thrown_at_ = now;
      episode_reward_ = 0;
      lift_rewarded_ = false;
      state_ = State::kWatching;
      return;
    }
    case State::kWatching: {
      for (const auto& e : p.events()) {
        if (e.actor() != options_.agent || e.object() != options_.object) continue;
        if (e.kind() == wire::WorldEvent::LIFTED && !lift_rewarded_) {
          reward(options_.lift_reward, client);
          lift_rewarded_ = true;
        }
        if (e.kind() == wire::WorldEvent::DROPPED) {
          const Eigen::Vector3d at(e.position().x(), e.position().y(), 0);
          if ((at - me).norm() <= options_.success_radius) {
            reward(options_.return_reward, client);
            endEpisode(true, now);
          }
        }
      }
      if (state_ == State::kWatching && now - thrown_at_ > options_.episode_timeout) {
        endEpisode(false, now);
      }
      break;
    }
  }
  wire::Command wait;
  wait.mutable_wait();
  client.send(wait);
}

}  // namespace fetchworld::teacher
