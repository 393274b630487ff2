// Tests agent/control/AgentConfig: the shipped agent.json loads, and a
// mistake in it names the file and the field.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "TestPaths.h"
#include "agent/control/AgentConfig.h"
#include "common/ConfigReader.h"

using namespace fetchworld::agent;

TEST_CASE("the agent's configuration loads, and its mistakes name the file and field") {
  const AgentConfig c = AgentConfig::load(FETCHWORLD_AGENT_DATA_DIR "/agent.json");
  CHECK(c.min_strength == Approx(0.2));
  CHECK(c.evidence_prior == Approx(4.0));
  CHECK(c.disappointment_memory == Approx(20.0));
  CHECK(c.weak_plan_chance == Approx(0.3));
  CHECK(c.novelty == 0.0);  // exploration draws objects uniformly unless told otherwise
  CHECK(c.variation_chance == Approx(0.5));
  CHECK(c.variation_tries == 2);
  CHECK(c.salience_memory == Approx(30.0));
  CHECK(c.remedy_chance == Approx(1.0));
  CHECK(c.miner.actions == std::vector<std::string>{"try"});
  CHECK(c.avoid == "(EvaluationLink (PredicateNode \"Punishment\"))");
  CHECK(c.avoid_paths == 3);
  CHECK(c.instant_memory == Approx(3.0));
  CHECK(c.weigh_evidence);  // a plan on a single case is a weak plan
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
  with("exploration", "weak_plan_chance", 2);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.weak_plan_chance: expected a probability, from 0 to 1");
  with("exploration", "novelty", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.novelty: expected a number from 0 to 4");
  with("planning", "weigh_evidence", 1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.weigh_evidence: expected true or false");
  with("exploration", "variation_chance", -0.1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.variation_chance: expected a probability, from 0 to 1");
  with("exploration", "variation_tries", 1.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.variation_tries: expected a whole number from 0 to 1000");
  with("exploration", "salience_memory", 0);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.salience_memory: expected seconds, more than 0");
  with("exploration", "novelty", 0.5);
  CHECK(AgentConfig::load(path).novelty == Approx(0.5));
  with("exploration", "remedy_chance", 1.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.remedy_chance: expected a probability, from 0 to 1");
  with("exploration", "remedy_chance", 0.25);
  CHECK(AgentConfig::load(path).remedy_chance == Approx(0.25));
  with("planning", "max_steps", 2.5);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.max_steps: expected a whole number from 1 to 100000000");
  with("planning", "instant_memory", -1);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.instant_memory: expected seconds, at least 0");
  with("planning", "avoid_paths", 101);
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.avoid_paths: expected a whole number from 0 to 100");
  // What the file names overrides the default; the rest stays.
  with("planning", "min_strength", 0.4);
  const AgentConfig changed = AgentConfig::load(path);
  CHECK(changed.min_strength == Approx(0.4));
  CHECK(changed.weak_plan_chance == Approx(0.3));
  std::filesystem::remove_all(dir);
}
