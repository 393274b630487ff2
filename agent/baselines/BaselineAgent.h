#pragma once
// A baseline learner as an agent of the same world: agentd's object
// recognition and action vocabulary (agent.json), a StateAbstraction of what
// it sees, and a Learner that chooses among the applicable actions, each
// action with its perceived object ("goto person-1"). A decision is taken when
// the previous action ended (or action_timeout passed) and decision_period
// has passed since the last; the rewards received in between are the
// previous decision's; a new episode ends the last decision's episode. A
// goto follows its target when it moves, as agentd's does.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agent/baselines/BaselineConfig.h"
#include "agent/baselines/Learner.h"
#include "agent/baselines/StateAbstraction.h"
#include "agent/perception/ObjectRecognizer.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

class BaselineAgent {
 public:
  BaselineAgent(BaselineConfig config, std::uint64_t seed);

  // One percept frame; the command to send now, if any.
  std::optional<wire::Command> onPercept(const wire::Percept& percept);
  // The command onPercept returned last went out under `request_id`.
  void sent(std::uint64_t request_id);
  // The server refused it: the action is over.
  void rejected(std::uint64_t request_id);

  const Learner& learner() const { return *learner_; }
  std::uint64_t decisions() const { return decisions_; }
  std::uint64_t episodes() const { return episodes_; }

 private:
  struct Choice {
    std::string key;  // "goto person-1"
    const ActionDefinition* action = nullptr;
    const PerceivedObject* object = nullptr;
  };
  std::vector<Choice> applicable() const;
  std::optional<wire::Command> commandFor(const Choice& choice);
  std::vector<std::string> keys(const std::vector<Choice>& choices) const;

  BaselineConfig config_;
  std::mt19937_64 rng_;
  ObjectRecognizer objects_;
  StateAbstraction states_;
  std::unique_ptr<Learner> learner_;

  struct Decision {
    std::string state;
    std::string action;
  };
  std::optional<Decision> last_;  // awaiting its outcome
  double reward_ = 0;             // received since the last decision
  double last_decision_time_ = -1e9;
  struct Running {
    std::uint64_t request_id = 0;  // 0 until sent
    double started = 0;
    std::string object;  // a goto's target, followed when it moves
    Eigen::Vector3d aimed_at = Eigen::Vector3d::Zero();
  };
  std::optional<Running> running_;
  std::uint64_t decisions_ = 0;
  std::uint64_t episodes_ = 0;
};

}  // namespace fetchworld::agent
