// Tests agent/control/AgentConfig: the shipped agent.json loads, and a
// mistake in it names the file and the field.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "TestPaths.h"
#include "agent/control/AgentConfig.h"
#include "common/ConfigReader.h"

using namespace fetchworld::agent;

TEST_CASE("the agent's configuration loads, and its mistakes name the file and field") {
  const AgentConfig c = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  CHECK(c.planning.min_strength == Approx(0.2));
  CHECK(c.planning.evidence_prior == Approx(4.0));
  CHECK(c.expectation.disappointment_memory == Approx(20.0));
  CHECK(c.planning.weak_plan_chance == Approx(0.3));
  CHECK(c.exploration.novelty == 0.0);  // exploration draws objects uniformly unless told otherwise
  CHECK(c.variation.chance == Approx(0.5));
  CHECK(c.variation.tries == 2);
  CHECK(c.variation.proofs == 4);
  CHECK(c.exploration.salience_memory == Approx(30.0));
  CHECK(c.execution.remedy_chance == Approx(1.0));
  CHECK(c.miner.actions == std::vector<std::string>{"try"});
  CHECK(c.avoid == "(EvaluationLink (PredicateNode \"Punishment\"))");
  CHECK(c.planning.avoid_paths == 3);
  CHECK(c.planning.instant_memory == Approx(3.0));
  CHECK(c.planning.weigh_evidence);  // a plan on a single case is a weak plan
  CHECK(c.miner.single_case_targets == std::vector<std::string>{"Reward", "Punishment"});

  // A copy of the data directory with one planning field wrong.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fetchworld-agent-config-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& f : std::filesystem::directory_iterator(FETCHWORLD_AGENT_DATA_DIR)) {
    std::filesystem::copy_file(f.path(), dir / f.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
  const std::string path = (dir / "agent.json").string();
  auto with = [&](const char* section, const char* key, double value) {
    nlohmann::json doc =
        fetchworld::ConfigReader::loadFile(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
    doc[section][key] = value;
    std::ofstream(path) << doc.dump(2);
  };
  with("planning", "evidence_prior", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.evidence_prior: expected a number of at least 0");
  with("planning", "weak_plan_chance", 2);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.weak_plan_chance: expected a probability, from 0 to 1");
  with("exploration", "novelty", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.novelty: expected a number from 0 to 4");
  with("planning", "weigh_evidence", 1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.weigh_evidence: expected true or false");
  with("variation", "chance", -0.1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": variation.chance: expected a probability, from 0 to 1");
  with("variation", "tries", 1.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": variation.tries: expected a whole number from 0 to 1000");
  with("variation", "unplannable_wait", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": variation.unplannable_wait: expected seconds, at least 0");
  // A field in another part's section is refused, naming the section.
  with("exploration", "variation_chance", 0.5);
  CHECK_THROWS_WITH(AgentConfig::load(path), Catch::Contains("exploration.variation_chance"));
  with("exploration", "salience_memory", 0);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.salience_memory: expected seconds, more than 0");
  with("exploration", "novelty", 0.5);
  CHECK(AgentConfig::load(path).exploration.novelty == Approx(0.5));
  with("execution", "remedy_chance", 1.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": execution.remedy_chance: expected a probability, from 0 to 1");
  with("execution", "remedy_chance", 0.25);
  CHECK(AgentConfig::load(path).execution.remedy_chance == Approx(0.25));
  with("kinds", "min_inheritance", 1.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": kinds.min_inheritance: expected a degree, from 0 to 1");
  with("kinds", "max_bindings", 8);
  CHECK(AgentConfig::load(path).kinds.max_bindings == 8);
  with("expectation", "goal_wait", 5);
  CHECK(AgentConfig::load(path).expectation.goal_wait == Approx(5));
  with("planning", "max_steps", 2.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.max_steps: expected a whole number from 1 to 100000000");
  with("planning", "instant_memory", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.instant_memory: expected seconds, at least 0");
  with("planning", "avoid_paths", 101);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.avoid_paths: expected a whole number from 0 to 100");
  // The goal is the configuration's to state: no default stands in for it.
  {
    nlohmann::json doc =
        fetchworld::ConfigReader::loadFile(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
    doc.erase("goal");
    std::ofstream(path) << doc.dump(2);
  }
  CHECK_THROWS_WITH(AgentConfig::load(path), Catch::StartsWith(path + ": goal: "));
  // What the file names overrides the default; the rest stays.
  with("planning", "min_strength", 0.4);
  const AgentConfig changed = AgentConfig::load(path);
  CHECK(changed.planning.min_strength == Approx(0.4));
  CHECK(changed.planning.weak_plan_chance == Approx(0.3));
  // --print-config: every value in force, with where it comes from.
  std::ostringstream printed;
  changed.print(printed);
  CHECK_THAT(printed.str(), Catch::Contains("planning.min_strength = 0.4  (" + path + ")"));
  CHECK_THAT(printed.str(),
             Catch::Contains("planning.period = 0.5  (default)"));
  CHECK_THAT(printed.str(), Catch::Contains("kinds.max_bindings = 32  (default)"));
  CHECK_THAT(printed.str(), Catch::Contains("execution.remedy_chance = 1.0  (default"));
  std::filesystem::remove_all(dir);
}
