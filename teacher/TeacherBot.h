#pragma once
// A teacher run from a Curriculum: each episode it resets the world, sets it
// up as the stage says (its own place, objects placed or hidden, throws, a
// cue), watches what the agent does, rewards or punishes it as the stage's
// rules fire, and ends the episode when a rule ends it or on timeout. It
// judges only from what it observes (RewardJudge).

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
#include "teacher/RewardJudge.h"

namespace fetchworld::teacher {

struct EpisodeRecord {
  int episode = 0;  // from 1, over all stages
  std::string stage;
  double reward = 0;  // the sum given, punishments included
  int punishments = 0;
  std::string cue;       // what was said
  bool success = false;  // a rewarding rule ended it, with no punishment
  double seconds = 0;    // simulated, from the throw to success or timeout
  int agent_commands = 0;

  nlohmann::json toJson() const;
};

class TeacherBot {
 public:
  // `self` is the teacher's avatar, `agent` the avatar it teaches.
  TeacherBot(Curriculum curriculum, std::string self, std::string agent);

  // Acts on one percept through `client`, always ending the client's turn.
  // Throws ConfigError on the first percept if the curriculum names an
  // object or avatar the world does not have.
  // Returns the record of an episode that ended in this frame, if any.
  std::optional<EpisodeRecord> onPercept(const wire::Percept& percept, Client& client);

  // Whether teaching ends when the criterion is met (the default) or goes on
  // through the last stage's episodes (a soak, a long demonstration).
  void setStopAtCriterion(bool stop) { stop_at_criterion_ = stop; }
  // Done teaching: the last episode ended, and the world was reset once more
  // so that every agent is told it ended (an agent knows an episode's end
  // only by the next reset).
  bool finished() const { return finished_ && ended_told_; }
  bool criterionMet() const { return criterion_met_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  const Curriculum& curriculum() const { return curriculum_; }
  // The summary: criterion_met, episodes_to_criterion, success_rate_last10, sim_seconds, ...
  nlohmann::json summary(double sim_seconds, double wall_seconds) const;
  // "stage 1, episode 4: 3 successes (last: success in 5.2 s)"
  std::string progressLine() const;
  // The progress for those who watch (wire::Mind): progressInWords, and
  // episode, stage, stages, stage_episodes, successes, rewards (given, all
  // episodes) and criterion_met as counters: a page that joins late shows these.
  wire::Mind publicMind() const;
  // "stage 2 of 2 (fetch), episode 14: 6 of the last 10 met; criterion 9 of 10"
  std::string progressInWords() const;

 private:
  enum class State { kReset, kSetup, kScript, kWatching, kPause };
  bool stop_at_criterion_ = true;
  const Stage& stage() const { return curriculum_.stages[stage_index_]; }
  // The episode's set-up as commands at times from its start.
  void planSetup(const wire::Percept& p);
  void runScript(const wire::Percept& p, Client& client);
  void endEpisode(bool success, double now);
  bool metOver(int successes, int window, bool per_cue) const;  // over the stage's latest episodes
  double uniform(double low, double high);
  std::size_t index(std::size_t n);     // one of n at random
  std::size_t nextCue(const Setup& s);  // the index of this episode's cue

  struct Scripted {
    double at = 0;  // seconds after the set-up began
    wire::Command command;
    std::vector<wire::Command> alternatives;  // tried in turn when one is refused
    // Done once the agent faces this point too (a hiding it is to watch), or
    // kWatchWait seconds after `at` if it never does.
    std::optional<Eigen::Vector3d> watched;
  };
  // Whether the agent, in `p`, faces `point` (within kWatchAngle of its heading).
  bool agentFaces(const wire::Percept& p, const Eigen::Vector3d& point) const;

  Curriculum curriculum_;
  std::string self_, agent_;
  std::mt19937_64 rng_;
  State state_ = State::kReset;
  std::size_t stage_index_ = 0;
  int stage_episodes_ = 0;
  RewardJudge judge_;
  std::vector<Scripted> script_;
  double setup_at_ = 0;
  std::string cue_, cued_, thrown_;
  bool cue_said_ = false;               // this episode's cue was said in its set-up
  std::vector<std::size_t> cue_round_;  // balanced cues not yet said this round
  std::size_t cue_round_stage_ = 0;
  double thrown_at_ = 0, pause_until_ = 0, episode_reward_ = 0;
  int rewards_given_ = 0;  // rewards and punishments sent, all episodes
  int agent_commands_ = 0, punishments_ = 0;
  bool finished_ = false, criterion_met_ = false, names_checked_ = false;
  bool ended_told_ = false;  // the reset after the last episode was sent
  bool timed_out_ = false;   // the episode that ended ran out of time
  int episodes_to_criterion_ = -1;
  std::vector<EpisodeRecord> episodes_;
};

}  // namespace fetchworld::teacher
