#pragma once
// A hand-written fetch player in the agent role, for `scripts/demo --scripted`
// and the integration tests that check the world and the teacher apart from
// the learning agent: it knows the colours of the object and of the teacher,
// and plays fetch from polygon vision alone. (Not the agent: agent/ knows no game.)

#include <cstdint>
#include <map>

#include <Eigen/Core>

#include "common/Client.h"
#include "fetchworld.pb.h"

namespace fetchworld::teacher {

struct FetcherOptions {
  Eigen::Vector3f object_colour{0.9f, 0.1f, 0.1f};
  Eigen::Vector3f teacher_colour{0.2f, 0.3f, 0.9f};
  std::string cue = "fetch";
  double lift_distance = 0.75;   // horizontal distance at which to try a lift
  double retarget_period = 0.5;  // simulated seconds between gotos to a moving target
  double search_turn = 0.9;      // radians to turn when the target is not in view
};

class ScriptedFetcher {
 public:
  enum class Phase { kWaiting, kSeeking, kReturning, kDone };

  explicit ScriptedFetcher(FetcherOptions options = {});

  // Acts on one percept through `client`, always ending the client's turn.
  void onPercept(const wire::Percept& percept, Client& client);

  Phase phase() const { return phase_; }
  int lifts() const { return lifts_; }
  int drops() const { return drops_; }
  double rewardTotal() const { return reward_total_; }
  int rewardsReceived() const { return rewards_received_; }
  bool sawOnlyPolygons() const { return saw_only_polygons_; }

 private:
  void approach(const Eigen::Vector3d& target, double now, Client& client);
  void search(Client& client);

  FetcherOptions options_;
  Phase phase_ = Phase::kWaiting;
  std::uint64_t action_ = 0;  // the running persistent action, 0 if none
  double last_goto_ = -1e9;
  int lifts_ = 0;
  int drops_ = 0;
  int rewards_received_ = 0;
  double reward_total_ = 0;
  bool saw_only_polygons_ = true;
  bool goto_done_ = false;
};

}  // namespace fetchworld::teacher
