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
  CHECK(c.miner.actions == std::vector<std::string>{"try"});

  // A copy of the data directory with one planning field wrong.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fetchworld-agent-config-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  for (const auto& f : std::filesystem::directory_iterator(FETCHWORLD_AGENT_DATA_DIR)) {
    std::filesystem::copy_file(f.path(), dir / f.path().filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
  std::ifstream in(dir / "agent.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string good = "\"min_strength\": 0.2";
  REQUIRE(text.find(good) != std::string::npos);
  text.replace(text.find(good), good.size(), good + ", \"evidence_prior\": -1");
  std::ofstream(dir / "agent.json") << text;
  const std::string path = (dir / "agent.json").string();
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": planning.evidence_prior: expected a number of at least 0");
  const std::string chance = "\"weak_plan_chance\": 0.3";
  text.replace(text.find(", \"evidence_prior\": -1"), 22, "");
  REQUIRE(text.find(chance) != std::string::npos);
  text.replace(text.find(chance), chance.size(), "\"weak_plan_chance\": 2");
  std::ofstream(dir / "agent.json") << text;
  CHECK_THROWS_WITH(AgentConfig::load(path),
                    path + ": exploration.weak_plan_chance: expected a probability, from 0 to 1");
  std::filesystem::remove_all(dir);
}
