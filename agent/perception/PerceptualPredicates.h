#pragma once
// Perceptual predicates (section 4 of the paper), declared in a data file and
// evaluated each frame into events on the timeline: near(me, X), holding(X),
// moving(X), X by Y (two objects), A carrying X (another body), the word heard last and running
// actions are persistent; speech, reward, tried and finished actions are instantaneous. The names
// come from the data file; the code only knows the kinds of sensor that ground them.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "agent/atoms/AtomSpace.h"
#include "agent/events/EventStore.h"
#include "agent/perception/CarriedObjects.h"
#include "agent/perception/ObjectRecognizer.h"
#include "agent/perception/ObjectRelations.h"
#include "fetchworld.pb.h"

namespace fetchworld::agent {

enum class PredicateSource {
  kNearSelf,       // persistent: an object within `distance` of the avatar (one or more)
  kNearObjects,    // persistent: two objects within `distance` of each other (ObjectRelations)
  kCarried,        // persistent: a thing another body carries (CarriedObjects)
  kHolding,        // persistent: the object at the hand while holding
  kMoving,         // persistent: an object faster than `speed`
  kSelfMoving,     // persistent: the agent's own body faster than `speed`
  kHeard,          // instantaneous: a word heard
  kHeardLast,      // persistent: the word heard last, until another or a new episode
  kReward,         // instantaneous: a reward percept of positive value
  kPunishment,     // instantaneous: a reward percept of negative value
  kActionTried,    // instantaneous: an action was sent
  kActionDone,     // instantaneous: the world reported it done
  kActionRunning,  // persistent: from sending until done or failed
};

struct PredicateDefinition {
  std::string name;
  PredicateSource source;
  double threshold = 0;      // distance or speed
  RelationOptions relation;  // of near_objects
};

struct PredicateSet {
  std::string self = "me";
  std::vector<PredicateDefinition> predicates;

  // The predicate a sensor grounds (the first, for near_self).
  const PredicateDefinition* bySource(PredicateSource s) const;
  // Throws ConfigError naming the file and field.
  static PredicateSet load(const std::string& path);
  static PredicateSet parse(const std::string& json_text, const std::string& source);
};

class PredicateEvaluator {
 public:
  PredicateEvaluator(PredicateSet predicates, AtomSpace& space, EventStore& events);

  // Evaluates the frame's predicates: persistent ones that became true begin
  // an event, those that stopped end theirs; instantaneous ones are recorded.
  void update(const wire::Percept& percept, const ObjectRecognizer& objects);

  // The agent sent an action, (ExecutionLink (GroundedSchemaNode name) args...).
  void actionSent(std::uint64_t request_id, Handle execution, double time);
  // The server refused it: it ends at once, not done.
  void actionRejected(std::uint64_t request_id, double time);
  // `request_id` carries on the action sent as `earlier` (a goto re-aimed at
  // its moving target): one try, which ends when the new request ends.
  void actionContinued(std::uint64_t earlier, std::uint64_t request_id);

  // (EvaluationLink (PredicateNode name) args...), added to the space.
  Handle evaluation(const std::string& predicate, std::vector<Handle> arguments);
  Handle objectNode(const std::string& name);
  // The agent itself, as its predicates name it ("me").
  Handle selfNode() const { return self_; }

 private:
  void settle(const PredicateDefinition& predicate, const std::unordered_set<Handle>& now_true,
              double time);
  // Things by each other, and things others carry.
  void updateRelations(const wire::Percept& p, const ObjectRecognizer& objects);

  PredicateSet predicates_;
  AtomSpace& space_;
  EventStore& events_;
  Handle self_;
  std::unordered_map<std::string, std::unordered_set<Handle>> true_;  // by predicate
  struct Relation {
    std::size_t predicate;  // index into predicates_.predicates
    ObjectRelations source;
    std::vector<ObjectRelations::Pair> now;
  };
  std::vector<Relation> relations_;  // of the near_objects predicates, in their order
  Handle last_heard_;                // of kHeardLast, while it holds
  struct Sent {
    Handle execution;
    Handle running;  // the open action_running event's atom, if that predicate exists
  };
  std::unordered_map<std::uint64_t, Sent> sent_;
};

}  // namespace fetchworld::agent
