// Tests teacher/Curriculum and teacher/Condition: the shipped curricula, the
// teaching language's forms, and errors in curricula.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "TestPaths.h"
#include "common/ConfigReader.h"
#include "simserver/world/WorldSpec.h"
#include "teacher/Curriculum.h"

using namespace fetchworld;
using teacher::Condition;
using teacher::Curriculum;
using teacher::Target;

namespace {
const char* kOneStage = R"J("stages": [{"name": "s", "episodes": 1, "sequence": ["holding x"]}])J";
std::string with(const std::string& fields) {
  return "{" + fields + (fields.empty() ? "" : ", ") + kOneStage + "}";
}
}  // namespace

TEST_CASE("the fetch curriculum has the paper's two stages") {
  const Curriculum c = Curriculum::load(FETCHWORLD_CURRICULA_DIR "/fetch.json");
  REQUIRE(c.stages.size() == 2);
  REQUIRE(c.stages[0].rewards.size() == 1);
  const auto& s1 = c.stages[0].rewards[0].when;
  REQUIRE(s1.size() == 1);
  CHECK(s1[0].kind == Condition::Kind::kHolding);
  CHECK(s1[0].targets[0].name == "ball");
  const auto& s2 = c.stages[1].rewards[0].when;
  REQUIRE(s2.size() == 3);
  CHECK(s2[1].kind == Condition::Kind::kDone);
  CHECK(s2[1].action == "goto");
  CHECK(s2[1].targets[0].kind == Target::Kind::kTeacher);
  CHECK(s2[2].action == "drop");
  CHECK(c.criterion.successes == 9);
  CHECK(c.criterion.of_last == 10);
  CHECK(c.stages[1].setup.throw_objects == std::vector<std::string>{"ball"});
  REQUIRE(c.stages[1].setup.cues.size() == 1);
  CHECK(c.stages[1].setup.cues[0].say == "fetch");
  CHECK(c.floor() == 15);  // 5 episodes of stage 1, then 9 of 10
}

TEST_CASE("every shipped curriculum parses") {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(FETCHWORLD_CURRICULA_DIR)) {
    if (f.path().extension() != ".json" || f.path().filename() == "suite.json") continue;
    INFO(f.path());
    const Curriculum c = Curriculum::load(f.path().string());
    CHECK(c.floor() >= c.criterion.of_last);
    ++n;
  }
  CHECK(n >= 2);
}

TEST_CASE("the teaching language's steps") {
  Condition c = Condition::parse("not holding any(red,ball) within 2.5");
  CHECK(c.negated);
  CHECK(c.kind == Condition::Kind::kHolding);
  CHECK(c.within == 2.5);
  REQUIRE(c.targets.size() == 1);
  CHECK(c.targets[0].kind == Target::Kind::kAny);
  CHECK(c.targets[0].attributes == std::vector<std::string>{"red", "ball"});
  c = Condition::parse("near cued corner");
  CHECK(c.kind == Condition::Kind::kNear);
  CHECK(c.targets[0].kind == Target::Kind::kCued);
  CHECK(c.targets[1].name == "corner");
  c = Condition::parse("done bark");
  CHECK(c.kind == Condition::Kind::kDone);
  CHECK(c.action == "bark");
  CHECK(c.targets.empty());
  c = Condition::parse("heard sit");
  CHECK(c.kind == Condition::Kind::kHeard);
  CHECK(c.word == "sit");
  CHECK_THROWS_WITH(Condition::parse("done drop"), "'done drop' needs what it was done to");
  CHECK_THROWS_WITH(Condition::parse("holding x within soon"),
                    "'within' takes a positive number of seconds, got 'soon'");
  CHECK_THROWS_WITH(Condition::parse("holding any()"), "any() names no attribute");
  CHECK_THROWS_WITH(Condition::parse("fly ball"), Catch::StartsWith("expected '[not] holding T'"));
}

TEST_CASE("rules with punishment, set-up, schedules") {
  const Curriculum c = Curriculum::parse(R"J({
    "attributes": {"red": {"colour": [0.9, 0.1, 0.1]}, "ball": {"shape": "sphere"}},
    "places": {"corner": [3, 3]},
    "setup": {"throw": {"objects": ["ball", "ball2"], "aim": "centre"},
              "cues": [{"say": "red", "target": "ball"}, "go"]},
    "stages": [
      {"name": "a", "episodes": 30, "until": {"successes": 4, "of_last": 5},
       "rewards": [{"when": ["holding any(red,ball)", "near agent corner"], "value": 2},
                   {"when": ["done bark"], "value": -1}]},
      {"name": "b", "episodes": 20,
       "setup": {"throw": {"objects": []}, "place": [{"object": "ball", "behind": "crate"}],
                 "teacher": {"region": [[-4, -4], [-2, 4]]}},
       "rewards": [{"when": ["holding cued"], "value": 1}]}
    ]})J",
                                         "c.json");
  REQUIRE(c.stages.size() == 2);
  const auto& a = c.stages[0];
  CHECK(a.rewards[0].value == 2);
  CHECK(a.rewards[0].ends_episode);
  CHECK(a.rewards[1].value == -1);
  CHECK_FALSE(a.rewards[1].ends_episode);  // a punishment goes on by default
  CHECK(a.setup.aim_at_centre);
  CHECK(a.setup.cues[1].target.empty());
  const auto& b = c.stages[1];
  CHECK(b.setup.throw_objects.empty());  // the stage's own set-up...
  CHECK(b.setup.cues.size() == 2);       // ...over the curriculum's
  REQUIRE(b.setup.placements.size() == 1);
  CHECK(b.setup.placements[0].behind == std::vector<std::string>{"crate"});
  CHECK(b.setup.placements[0].seen);
  REQUIRE(b.setup.teacher_region);
  CHECK(b.setup.teacher_region->low.x() == -4);
  CHECK(c.floor() == 5 + 10);  // stage a may end after 5 episodes
}

TEST_CASE("curriculum mistakes name the file and the field") {
  CHECK_THROWS_WITH(Curriculum::parse(R"J({"stages": []})J", "c.json"),
                    "c.json: stages: expected at least one stage");
  CHECK_THROWS_WITH(
      Curriculum::parse(R"J({"stages": [{"name": "s", "episodes": 1, "sequence": ["fly ball"]}]})J",
                        "c.json"),
      Catch::StartsWith("c.json: stages[0].sequence[0]: expected '[not] holding T'"));
  CHECK_THROWS_WITH(Curriculum::parse(with(R"J("throw": {"speed": [5, 2]})J"), "c.json"),
                    "c.json: throw.speed: expected [low, high] with 0 < low <= high <= 30 m/s");
  CHECK_THROWS_WITH(
      Curriculum::parse(with(R"J("criterion": {"successes": 11, "of_last": 10})J"), "c.json"),
      "c.json: criterion.successes: expected 1 <= successes <= of_last");
  // Counts and seeds are whole numbers a double represents exactly.
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"J({"stages": [{"name": "s", "episodes": 2.5, "sequence": ["holding x"]}]})J", "c.json"),
      "c.json: stages[0].episodes: expected a whole number from 1 to 1000000");
  CHECK_THROWS_WITH(Curriculum::parse(with(R"J("seed": 1e30)J"), "c.json"),
                    "c.json: seed: expected a whole number from 0 to 9007199254740992");
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"J({"stages": [{"name": "s", "episodes": 1, "rewards": [{"when": ["holding any(blue)"]}]}]})J",
          "c.json"),
      "c.json: stages[0].rewards[0].when[0]: no attribute 'blue' in 'attributes'");
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"J({"stages": [{"name": "s", "episodes": 1, "sequence": ["holding cued"]}]})J",
          "c.json"),
      "c.json: stages[0].rewards: a step names 'cued' but no cue of the stage's setup has a "
      "target");
  CHECK_THROWS_WITH(Curriculum::parse(with(R"J("setup": {"place": [{"object": "b"}]})J"), "c.json"),
                    "c.json: setup.place[0].region: expected either 'region' or 'behind'");
  CHECK_THROWS_WITH(
      Curriculum::parse(with(R"J("setup": {"teacher": {"region": [[1, 1], [0, 0]]}})J"), "c.json"),
      "c.json: setup.teacher.region: expected the first corner's x and y at most the second's");
  CHECK_THROWS_WITH(Curriculum::parse(with(R"J("object": "ball", "setup": {})J"), "c.json"),
                    "c.json: setup: expected either 'setup' or the short forms 'object', 'throw' "
                    "and 'cue'");
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"J({"stages": [{"name": "s", "episodes": 1, "rewards": [{"when": ["done bark"], "value": 1e9}]}]})J",
          "c.json"),
      "c.json: stages[0].rewards[0].value: expected -1000 to 1000");
}

TEST_CASE("the task suite names at least ten tasks, each a world and a curriculum that load") {
  const nlohmann::json suite = ConfigReader::loadFile(FETCHWORLD_CURRICULA_DIR "/suite.json");
  REQUIRE(suite.at("tasks").size() >= 10);
  for (const auto& t : suite.at("tasks")) {
    INFO(t.dump());
    const Curriculum c = Curriculum::load(std::string(FETCHWORLD_CURRICULA_DIR "/") +
                                          t.at("curriculum").get<std::string>());
    const sim::WorldSpec w = sim::WorldSpec::load(std::string(FETCHWORLD_WORLDS_DIR "/") +
                                                  t.at("world").get<std::string>());
    CHECK(c.floor() > 0);
    CHECK_FALSE(w.objects.empty());
    // Everything the curriculum names is in its world.
    std::set<std::string> known;
    for (const auto& o : w.objects) known.insert(o.name);
    for (const auto& a : w.avatars) known.insert(a.name);
    CHECK_NOTHROW(c.checkNames(known));
  }
}

TEST_CASE("a curriculum naming what its world lacks is refused with the field") {
  const Curriculum c = Curriculum::parse(
      R"J({"setup": {"throw": {"objects": ["ball"]}},
           "stages": [{"name": "s", "episodes": 1, "sequence": ["holding bal"]}]})J",
      "c.json");
  CHECK_THROWS_WITH(c.checkNames({"ball", "teacher", "dog"}),
                    "c.json: stages[0].rewards[0].when[0]: no object, avatar or place 'bal' in "
                    "this world");
  CHECK_THROWS_WITH(c.checkNames({"bal", "teacher", "dog"}),
                    "c.json: stages[0].setup.throw.objects: no object, avatar or place 'ball' in "
                    "this world");
  CHECK_NOTHROW(c.checkNames({"ball", "bal"}));
}
