#pragma once
// A scripted teacher for the demo and the integration tests: each episode it
// resets the world, throws the object, says the cue, rewards a lift and a
// return to its feet, and ends the episode on success or timeout.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/Client.h"
#include "fetchworld.pb.h"

namespace fetchworld::teacher {

struct ScriptedTeacherOptions {
  std::string object = "ball";
  std::string agent = "dog";
  std::string cue = "fetch";
  int episodes = 3;
  double speed_min = 3.0, speed_max = 4.5;  // m/s
  double yaw_spread = 0.6;                  // radians either side of the teacher's facing
  double elevation = 0.5;                   // upward component of the throw direction
  double episode_timeout = 60.0;            // simulated seconds
  double success_radius = 1.2;              // a drop this near the teacher counts
  double lift_reward = 0.5;
  double return_reward = 1.0;
  std::uint64_t seed = 1;
};

struct EpisodeResult {
  int episode = 0;
  bool success = false;
  double seconds = 0;  // simulated, from the throw to the return or the timeout
  double reward = 0;
};

class ScriptedTeacher {
 public:
  explicit ScriptedTeacher(ScriptedTeacherOptions options);

  // Acts on one percept through `client`, always ending the client's turn.
  void onPercept(const wire::Percept& percept, Client& client);

  bool finished() const { return static_cast<int>(results_.size()) >= options_.episodes; }
  // True while an episode is under way (between the throw and its end).
  bool watching() const { return state_ == State::kWatching; }
  const std::vector<EpisodeResult>& results() const { return results_; }

 private:
  enum class State { kReset, kThrow, kWatching, kPause };
  void endEpisode(bool success, double now);
  void reward(double value, Client& client);

  ScriptedTeacherOptions options_;
  std::mt19937_64 rng_;
  State state_ = State::kReset;
  double thrown_at_ = 0;
  double pause_until_ = 0;
  double episode_reward_ = 0;
  bool lift_rewarded_ = false;
  std::vector<EpisodeResult> results_;
};

}  // namespace fetchworld::teacher
