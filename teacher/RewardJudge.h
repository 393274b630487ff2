#pragma once
// Judges a stage's reward rules from what the teacher observes, frame by
// frame. Each rule's steps must happen in order (a step's 'within' counting
// from the step before, or the episode's start); what a holding step found
// must still hold until the rule ends, unless a later step drops it; a drop
// after a near or goto step counts only near where that step went. A rule
// fires when its last step happens, then starts over once that step no
// longer holds, so that a state fires once per onset and an event each time.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/Footprint.h"
#include "fetchworld.pb.h"
#include "teacher/Curriculum.h"

namespace fetchworld::teacher {

class RewardJudge {
 public:
  // `agent` is the avatar taught, `teacher` the teacher's own.
  RewardJudge(const Curriculum& curriculum, std::string agent, std::string teacher);

  // A new episode of `rules`, at `time`; `cued` and `thrown` name what the
  // steps' "cued" and "thrown" stand for in it (empty: nothing).
  // `said`: words the teacher said in the set-up before `time`, heard in its first frame.
  void start(const std::vector<RewardRule>& rules, double time, std::string cued,
             std::string thrown, std::string said = "");
  // The indexes of the rules that fired in this frame.
  std::vector<std::size_t> judge(const wire::Percept& percept);

 private:
  struct Progress {
    std::size_t step = 0;
    double since = 0;                          // when the step before happened
    std::map<std::string, std::string> bound;  // any(...) as written -> the object it found
    bool has_place = false;
    Footprint place;  // where a near or goto step went
    bool armed = true;
    double holding_since = -1;  // when the step of 'for S' began to hold
    double cue_at = -1;         // when a first 'heard' step was heard
  };
  // Whether `c` holds in `p`; binds what it found into `g` when it does.
  bool holds(const Condition& c, const wire::Percept& p, Progress& g) const;
  // The names `t` can stand for, with their positions, in `p`.
  std::vector<std::pair<std::string, Footprint>> resolve(const Target& t, const wire::Percept& p,
                                                         const Progress& g) const;
  bool matches(const wire::SeenObject& o, const Target& t) const;
  // Back to the rule's first step; `keep_cue`: past a first 'heard' step already heard.
  void restart(Progress& g, const std::vector<Condition>& steps, bool keep_cue) const;
  // Where each avatar and object was in this frame: 'moving' compares with it.
  void remember(const wire::Percept& p);

  const Curriculum& curriculum_;
  std::string agent_, teacher_, cued_, thrown_;
  const std::vector<RewardRule>* rules_ = nullptr;
  std::vector<Progress> progress_;
  double start_ = 0;
  std::map<std::string, Eigen::Vector2d> last_seen_;
  std::string said_;  // heard in the first frame
  bool first_frame_ = false;
  double last_time_ = 0;
};

}  // namespace fetchworld::teacher
