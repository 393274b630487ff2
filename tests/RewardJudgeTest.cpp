// Tests teacher/RewardJudge on hand-made percepts: what each step of the
// teaching language observes, and when a rule fires.
#include <catch2/catch.hpp>

#include "common/WireGeometry.h"
#include "teacher/Curriculum.h"
#include "teacher/RewardJudge.h"

using namespace fetchworld;
using teacher::Curriculum;
using teacher::RewardJudge;

namespace {

Curriculum curriculum(const std::string& rules, const std::string& setup = "{}") {
  return Curriculum::parse(R"J({
    "setup": )J" + setup + R"J(,
    "attributes": {"red": {"colour": [0.9, 0.1, 0.1]}, "round": {"shape": "sphere"}},
    "places": {"corner": [4, 4]},
    "stages": [{"name": "s", "episodes": 1, "rewards": )J" +
                               rules + "}]}",
                           "test.json");
}

struct Scene {
  wire::Percept p;
  Scene(double time, Eigen::Vector3d dog, const std::string& holding = "") {
    p.set_time(time);
    auto* a = p.add_avatars();
    a->set_name("dog");
    setVec3(a->mutable_position(), dog);
    a->set_holding(holding);
    setVec3(a->mutable_size(), Eigen::Vector3d(0.8, 0.35, 0.5));
    auto* t = p.add_avatars();
    t->set_name("teacher");
    setVec3(t->mutable_position(), Eigen::Vector3d(-3, 0, 0.9));
    setVec3(t->mutable_size(), Eigen::Vector3d(0.8, 0.35, 0.5));
    object("red_ball", "sphere", {0.9, 0.1, 0.1}, {1, 0, 0.1});
    object("blue_ball", "sphere", {0.1, 0.1, 0.9}, {1, 1, 0.1});
  }
  void object(const std::string& id, const std::string& shape, Eigen::Vector3d rgb,
              Eigen::Vector3d at) {
    auto* o = p.add_objects();
    o->set_id(id);
    o->set_shape(shape);
    o->mutable_colour()->set_r(static_cast<float>(rgb.x()));
    o->mutable_colour()->set_g(static_cast<float>(rgb.y()));
    o->mutable_colour()->set_b(static_cast<float>(rgb.z()));
    setVec3(o->mutable_size(), Eigen::Vector3d(0.2, 0.2, 0.2));
    setVec3(o->mutable_position(), at);
  }
  Scene& event(wire::WorldEvent::Kind kind, const std::string& actor, const std::string& object,
               const std::string& text = "", Eigen::Vector3d at = Eigen::Vector3d::Zero()) {
    auto* e = p.add_events();
    e->set_kind(kind);
    e->set_actor(actor);
    e->set_object(object);
    e->set_text(text);
    setVec3(e->mutable_position(), at);
    return *this;
  }
};

}  // namespace

TEST_CASE("a punishment fires at each event, a state once per onset") {
  const Curriculum c = curriculum(
      R"J([{"when": ["done bark"], "value": -1}, {"when": ["holding any(red)"], "value": -1}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.2, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "bark").p) ==
        std::vector<std::size_t>{0});
  CHECK(judge.judge(Scene(0.3, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "bark").p) ==
        std::vector<std::size_t>{0});
  // Another's bark, and another action, are not the agent's bark.
  CHECK(judge.judge(Scene(0.4, {0, 0, 0}).event(wire::WorldEvent::ACTED, "teacher", "", "bark").p)
            .empty());
  CHECK(judge.judge(Scene(0.5, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p)
            .empty());
  CHECK(judge.judge(Scene(0.6, {0, 0, 0}, "blue_ball").p).empty());
  CHECK(judge.judge(Scene(0.7, {0, 0, 0}, "red_ball").p) == std::vector<std::size_t>{1});
  CHECK(judge.judge(Scene(0.8, {0, 0, 0}, "red_ball").p).empty());  // still the same onset
  CHECK(judge.judge(Scene(0.9, {0, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(1.0, {0, 0, 0}, "red_ball").p) == std::vector<std::size_t>{1});
}

TEST_CASE("a fetch of the red one: bound by attributes, dropped near where it went") {
  const Curriculum c = curriculum(
      R"J([{"when": ["holding any(red,round)", "near agent corner", "done drop any(red,round)"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge.judge(Scene(0.2, {3.5, 3.5, 0}, "red_ball").p).empty());
  // Dropped far from the corner: the rule starts over.
  CHECK(judge
            .judge(Scene(0.3, {0, 0, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {0, 0, 0})
                       .p)
            .empty());
  CHECK(judge.judge(Scene(0.4, {0, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.5, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge.judge(Scene(0.6, {3.5, 3.5, 0}, "red_ball").p).empty());
  CHECK(judge.judge(Scene(0.7, {3.6, 3.5, 0})
                        .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {3.8, 3.7, 0})
                        .p) == std::vector<std::size_t>{0});
  // The blue one never counts.
  judge.start(c.stages[0].rewards, 1, "", "");
  CHECK(judge.judge(Scene(1.1, {3.5, 3.5, 0}, "blue_ball").p).empty());
  CHECK(judge
            .judge(Scene(1.2, {3.5, 3.5, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "blue_ball", "", {3.5, 3.5, 0})
                       .p)
            .empty());
}

TEST_CASE("a drop releases the holding step: the rule goes on past it") {
  const Curriculum c = curriculum(
      R"J([{"when": ["holding red_ball", "done drop red_ball", "done goto teacher"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge
            .judge(Scene(0.2, {0, 0, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {0.3, 0, 0})
                       .p)
            .empty());
  // Not holding it any more is what the drop step asked for, not a break of the rule.
  CHECK(judge.judge(Scene(0.3, {-1, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.4, {-2.2, 0, 0}).p) == std::vector<std::size_t>{0});
  // Letting go without the drop step still sends the rule back.
  judge.start(c.stages[0].rewards, 1, "", "");
  CHECK(judge.judge(Scene(1.1, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge.judge(Scene(1.2, {0, 0, 0}).p).empty());
  CHECK(judge
            .judge(Scene(1.3, {-2.2, 0, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {-2, 0, 0})
                       .p)
            .empty());
}

TEST_CASE("a heard word, then an action within a time, 'cued' is the episode's target") {
  const Curriculum c = curriculum(
      R"J([{"when": ["heard sit", "done sit within 2"]}, {"when": ["not holding cued", "near agent cued"]}])J",
      R"J({"cues": [{"say": "blue", "target": "blue_ball"}]})J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "blue_ball", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}).event(wire::WorldEvent::SAID, "teacher", "", "now sit").p)
            .empty());
  // Too late: the sit must come within 2 s of the word.
  CHECK(judge.judge(Scene(2.5, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p)
            .empty());
  CHECK(judge.judge(Scene(3.0, {0, 0, 0}).event(wire::WorldEvent::SAID, "teacher", "", "sit").p)
            .empty());
  CHECK(judge.judge(Scene(3.5, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p) ==
        std::vector<std::size_t>{0});
  // Near the red ball is not near the cued (blue) one.
  CHECK(judge.judge(Scene(3.6, {1, -0.4, 0}).p).empty());
  CHECK(judge.judge(Scene(3.7, {1, 1.5, 0}).p) == std::vector<std::size_t>{1});
}

TEST_CASE("near is the gap between bodies, what is carried included") {
  // Two 0.8 m bodies nose to nose are 0.8 m apart centre to centre: judged by
  // centres, a teacher of 0.8 m could not be come near from the front.
  const Curriculum c = curriculum(R"J([{"when": ["near agent teacher"]}])J");
  REQUIRE(c.near_radius == 0.5);
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  // The teacher's body spans x from -3.4 to -2.6; the dog comes from the front.
  CHECK(judge.judge(Scene(0.1, {-1.6, 0, 0.9}).p).empty());  // a gap of 0.6 m
  CHECK(judge.judge(Scene(0.2, {-2.05, 0, 0.9}).p) == std::vector<std::size_t>{0});  // 0.15 m
  CHECK(c.near_radius < 3 - 2.05);  // though the centres are 0.95 m apart

  // What the dog holds before it is part of it.
  judge.start(c.stages[0].rewards, 1, "", "");
  auto facing = [](double time, double x, double ball_x) {
    Scene s(time, {x, 0, 0.9}, "red_ball");
    s.p.mutable_avatars(0)->set_yaw(3.14159265358979);
    setVec3(s.p.mutable_objects(0)->mutable_position(), Eigen::Vector3d(ball_x, 0, 0.9));
    return s;
  };
  CHECK(judge.judge(facing(1.1, -1.3, -1.85).p).empty());  // ball's front 0.65 m away
  // The body 0.55 m away, the ball's front 0.3 m.
  CHECK(judge.judge(facing(1.2, -1.65, -2.2).p) == std::vector<std::size_t>{0});
}

TEST_CASE("'for S': a state held throughout an interval, 'moving T' from frame to frame") {
  const Curriculum c = curriculum(R"J([{"when": ["heard stay", "not moving agent for 3"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}).event(wire::WorldEvent::SAID, "teacher", "", "stay").p)
            .empty());
  // Still for 2 s, then a step of 0.5 m in a tenth of a second: the interval starts again.
  double t = 0.2;
  for (; t < 2.2; t += 0.1) CHECK(judge.judge(Scene(t, {0, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(t, {0.5, 0, 0}).p).empty());
  t += 0.1;
  const double still_from = t;
  std::vector<std::size_t> fired;
  for (; fired.empty() && t < 10; t += 0.1) fired = judge.judge(Scene(t, {0.5, 0, 0}).p);
  CHECK(fired == std::vector<std::size_t>{0});
  CHECK(t - 0.1 - still_from == Approx(3).margin(0.11));
}

TEST_CASE("'moving T': put somewhere by the teacher is no motion of its own") {
  // An episode's set-up that placed the agent was punished as its moving after "stay".
  const Curriculum c = curriculum(R"J([{"when": ["moving agent"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.2, {2, 0, 0}).event(wire::WorldEvent::PLACED, "teacher", "dog", "").p)
            .empty());
  CHECK(judge.judge(Scene(0.3, {2, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.4, {2.5, 0, 0}).p) == std::vector<std::size_t>{0});
}

TEST_CASE("'and': states that hold together, in one frame, in any order") {
  const Curriculum c = curriculum(
      R"J([{"when": ["near red_ball corner and near blue_ball corner", "done goto teacher"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  Scene one(0.1, {0, 0, 0});
  one.p.mutable_objects(0)->mutable_position()->set_x(4);  // the red one by the corner
  one.p.mutable_objects(0)->mutable_position()->set_y(4);
  CHECK(judge.judge(one.p).empty());
  // Only one at a time is not both: then coming to the teacher pays nothing.
  CHECK(judge.judge(Scene(0.2, {-2.2, 0, 0}).p).empty());
  Scene both(0.3, {0, 0, 0});
  for (int i : {0, 1}) {
    both.p.mutable_objects(i)->mutable_position()->set_x(4 - 0.3 * i);
    both.p.mutable_objects(i)->mutable_position()->set_y(4);
  }
  CHECK(judge.judge(both.p).empty());
  Scene come = both;
  come.p.set_time(0.4);
  come.p.mutable_avatars(0)->mutable_position()->set_x(-2.2);
  CHECK(judge.judge(come.p) == std::vector<std::size_t>{0});
}

TEST_CASE("'done ACTION near P' is judged where it happens, and a sit elsewhere changes nothing") {
  const Curriculum c = curriculum(
      R"J([{"when": ["holding red_ball", "done drop red_ball near corner", "done sit near teacher"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {3.6, 3.6, 0}, "red_ball").p).empty());
  CHECK(judge
            .judge(Scene(0.2, {3.6, 3.6, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {3.9, 3.9, 0})
                       .p)
            .empty());
  // A sit far from the teacher is not the sit asked for, and does not send the rule back.
  CHECK(judge.judge(Scene(0.3, {0, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p)
            .empty());
  CHECK(judge.judge(Scene(0.4, {-2.2, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p) ==
        std::vector<std::size_t>{0});
  // A drop away from the corner does not count.
  judge.start(c.stages[0].rewards, 1, "", "");
  CHECK(judge.judge(Scene(1.1, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge
            .judge(Scene(1.2, {0, 0, 0})
                       .event(wire::WorldEvent::DROPPED, "dog", "red_ball", "", {0.3, 0, 0})
                       .p)
            .empty());
  CHECK(judge.judge(Scene(1.3, {-2.2, 0, 0}).event(wire::WorldEvent::ACTED, "dog", "", "sit").p)
            .empty());
}

TEST_CASE("a rule that begins with a word keeps it when a later step sends it back") {
  const Curriculum c =
      curriculum(R"J([{"when": ["heard fetch", "holding red_ball", "done goto teacher"]}])J");
  RewardJudge judge(c, "dog", "teacher");
  judge.start(c.stages[0].rewards, 0, "", "");
  CHECK(judge.judge(Scene(0.1, {0, 0, 0}).event(wire::WorldEvent::SAID, "teacher", "", "fetch").p)
            .empty());
  CHECK(judge.judge(Scene(0.2, {0, 0, 0}, "red_ball").p).empty());
  // Let go on the way: back to holding it, the word still heard.
  CHECK(judge.judge(Scene(0.3, {-1, 0, 0}).p).empty());
  CHECK(judge.judge(Scene(0.4, {0, 0, 0}, "red_ball").p).empty());
  CHECK(judge.judge(Scene(0.5, {-2.2, 0, 0}, "red_ball").p) == std::vector<std::size_t>{0});
}

TEST_CASE("steps with mistakes say what was expected") {
  using teacher::Condition;
  CHECK_THROWS_WITH(Condition::parse("holding ball for 0"),
                    "'for' takes a positive number of seconds, got '0'");
  CHECK_THROWS_WITH(Condition::parse("holding ball for 2 for 3"),
                    "'for' given twice in 'holding ball for 2 for 3'");
  CHECK_THROWS_WITH(Condition::parse("holding ball and done sit"),
                    "'and' joins states, not events: 'done sit'");
  CHECK_THROWS_WITH(Condition::parse("holding ball and"),
                    "'and' needs a step on each side, in 'holding ball and'");
  CHECK_THROWS_WITH(
      Condition::parse("holding ball within 2 and near a b"),
      "'within' and 'for' apply to the whole of 'holding ball within 2 and near a b'");
  const Condition both = Condition::parse("near a crate and not holding b for 2");
  CHECK(both.kind == Condition::Kind::kAll);
  REQUIRE(both.parts.size() == 2);
  CHECK(both.parts[1].negated);
  CHECK(both.for_seconds == 2);
  CHECK(both.everyTarget().size() == 3);
  const Condition sit = Condition::parse("done sit near teacher within 5");
  CHECK(sit.action == "sit");
  REQUIRE(sit.where.size() == 1);
  CHECK(sit.where[0].kind == teacher::Target::Kind::kTeacher);
  CHECK(sit.within == 5);
}
