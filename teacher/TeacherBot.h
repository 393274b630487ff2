#pragma once
// The teacher of the fetch experiment, run from a Curriculum: each episode it
// resets the world, throws the object, says the cue, watches what the agent
// does, rewards it when the current stage's sequence has happened, and ends
// the episode on success or timeout. It judges only from what it observes.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/Client.h"
#include "fetchworld.pb.h"
#include "teacher/Curriculum.h"

namespace fetchworld::teacher {

struct EpisodeRecord {
  int episode = 0;  // from 1, over all stages
  std::string stage;
  double reward = 0;
  bool success = false;
  double seconds = 0;  // simulated, from the throw to success or timeout
  int agent_commands = 0;

  nlohmann::json toJson() const;
};

class TeacherBot {
 public:
  // `self` is the teacher's avatar, `agent` the avatar it teaches.
  TeacherBot(Curriculum curriculum, std::string self, std::string agent);

  // Acts on one percept through `client`, always ending the client's turn.
  // Returns the record of an episode that ended in this frame, if any.
  std::optional<EpisodeRecord> onPercept(const wire::Percept& percept, Client& client);

  bool finished() const { return finished_; }
  bool criterionMet() const { return criterion_met_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  const Curriculum& curriculum() const { return curriculum_; }
  // The summary: criterion_met, episodes_to_criterion, success_rate_last10, sim_seconds, ...
  nlohmann::json summary(double sim_seconds, double wall_seconds) const;
  // "stage 1, episode 4: 3 successes (last: success in 5.2 s)"
  std::string progressLine() const;

 private:
  enum class State { kReset, kThrow, kWatching, kPause };
  const Stage& stage() const { return curriculum_.stages[stage_index_]; }
  bool judge(const wire::Percept& p);
  void endEpisode(bool success, double now);

  Curriculum curriculum_;
  std::string self_, agent_;
  std::mt19937_64 rng_;
  State state_ = State::kReset;
  std::size_t stage_index_ = 0;
  int stage_episodes_ = 0;
  std::size_t progress_ = 0;  // steps of the stage's sequence seen so far
  Eigen::Vector3d last_goto_ = Eigen::Vector3d::Zero();
  double thrown_at_ = 0, pause_until_ = 0, episode_reward_ = 0;
  int agent_commands_ = 0;
  bool finished_ = false, criterion_met_ = false;
  int episodes_to_criterion_ = -1;
  std::vector<EpisodeRecord> episodes_;
};

}  // namespace fetchworld::teacher
