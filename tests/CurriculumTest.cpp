// Tests teacher/Curriculum: the fetch curriculum file and errors in curricula.
#include <catch2/catch.hpp>

#include "TestPaths.h"
#include "common/ConfigReader.h"
#include "teacher/Curriculum.h"

using namespace fetchworld;
using teacher::Curriculum;
using teacher::StageStep;

TEST_CASE("the fetch curriculum has the paper's two stages") {
  const Curriculum c = Curriculum::load(FETCHWORLD_CURRICULA_DIR "/fetch.json");
  REQUIRE(c.stages.size() == 2);
  CHECK(c.stages[0].sequence.size() == 1);
  CHECK(c.stages[0].sequence[0].kind == StageStep::Kind::kHolding);
  CHECK(c.stages[0].sequence[0].target == "ball");
  REQUIRE(c.stages[1].sequence.size() == 3);
  CHECK(c.stages[1].sequence[1].kind == StageStep::Kind::kDoneGoto);
  CHECK(c.stages[1].sequence[1].target == "teacher");
  CHECK(c.stages[1].sequence[2].kind == StageStep::Kind::kDoneDrop);
  CHECK(c.criterion_successes == 9);
  CHECK(c.criterion_window == 10);
}

TEST_CASE("curriculum mistakes name the file and the field") {
  CHECK_THROWS_WITH(Curriculum::parse(R"({"stages": []})", "c.json"),
                    "c.json: stages: expected at least one stage");
  CHECK_THROWS_WITH(
      Curriculum::parse(R"({"stages": [{"name": "s", "episodes": 1, "sequence": ["fly ball"]}]})",
                        "c.json"),
      Catch::StartsWith("c.json: stages[0].sequence[0]: expected 'holding X', 'done goto X'"));
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"({"throw": {"speed": [5, 2]}, "stages": [{"name": "s", "episodes": 1, "sequence": ["holding x"]}]})",
          "c.json"),
      "c.json: throw.speed: expected [low, high] with 0 < low <= high <= 30 m/s");
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"({"criterion": {"successes": 11, "of_last": 10}, "stages": [{"name": "s", "episodes": 1, "sequence": ["holding x"]}]})",
          "c.json"),
      "c.json: criterion.successes: expected 1 <= successes <= of_last");
  // Counts and seeds are whole numbers a double represents exactly.
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"({"stages": [{"name": "s", "episodes": 2.5, "sequence": ["holding x"]}]})", "c.json"),
      "c.json: stages[0].episodes: expected a whole number from 1 to 1000000");
  CHECK_THROWS_WITH(
      Curriculum::parse(
          R"({"seed": 1e30, "stages": [{"name": "s", "episodes": 1, "sequence": ["holding x"]}]})",
          "c.json"),
      "c.json: seed: expected a whole number from 0 to 9007199254740992");
}
