// Every value has one home: the shipped data files state only what differs
// from the code's defaults. For each value a file names, the file is loaded
// without it; if nothing changes, the file restated a default (which could
// drift from the code's), and the test names the file and the key.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "TestPaths.h"
#include "agent/baselines/BaselineConfig.h"
#include "agent/control/AgentConfig.h"
#include "agent/mining/MinerOptions.h"
#include "common/ConfigReader.h"
#include "simserver/world/WorldSpec.h"

using namespace fetchworld;
namespace fs = std::filesystem;

namespace {

// The keys of `doc` (within the objects at `sections`, or at the top level for
// "") whose removal leaves `same` true of the loaded result.
std::vector<std::string> restated(const nlohmann::json& doc,
                                  const std::vector<std::string>& sections,
                                  const std::function<bool(const nlohmann::json&)>& same) {
  std::vector<std::string> out;
  for (const std::string& section : sections) {
    const nlohmann::json& at = section.empty() ? doc : doc.value(section, nlohmann::json::object());
    if (!at.is_object()) continue;
    for (const auto& [key, value] : at.items()) {
      if (key == "comment" || (section.empty() && value.is_object())) continue;
      nlohmann::json without = doc;
      (section.empty() ? without : without[section]).erase(key);
      try {
        if (same(without)) out.push_back(section.empty() ? key : section + "." + key);
      } catch (const ConfigError&) {
        // Required: no default stands in for it.
      }
    }
  }
  return out;
}

// A copy of the agent's data folder, for loading variations of its files.
struct DataCopy {
  fs::path dir = fs::temp_directory_path() / ("fetchworld-defaults-" + std::to_string(getpid()));
  DataCopy() {
    fs::create_directories(dir);
    for (const auto& f : fs::directory_iterator(FETCHWORLD_AGENT_DATA_DIR)) {
      fs::copy_file(f.path(), dir / f.path().filename(), fs::copy_options::overwrite_existing);
    }
  }
  ~DataCopy() { fs::remove_all(dir); }
  std::string write(const std::string& name, const nlohmann::json& doc) const {
    const std::string path = (dir / name).string();
    std::ofstream(path) << doc.dump(2);
    return path;
  }
};

std::string printed(const agent::AgentConfig& c) {
  std::ostringstream out;
  c.print(out);
  std::string text = out.str();
  // (Where each value comes from is what changes; the values are what count.)
  std::string values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    values += line.substr(0, line.find("  (")) + "\n";
  return values;
}

}  // namespace

TEST_CASE("the world files state only what differs from the world's defaults", "[defaults]") {
  for (const auto& f : fs::directory_iterator(FETCHWORLD_WORLDS_DIR)) {
    const std::string path = f.path().string();
    const nlohmann::json doc = ConfigReader::loadFile(path);
    const sim::WorldSpec full = sim::WorldSpec::load(path);
    const auto keys = restated(doc, {"room", "physics", "perception", "actions"}, [&](auto& w) {
      const sim::WorldSpec s = sim::WorldSpec::parse(w.dump(), path);
      return s.room == full.room && s.physics == full.physics && s.perception == full.perception &&
             s.actions == full.actions;
    });
    INFO(path);
    CHECK(keys == std::vector<std::string>{});
  }
}

TEST_CASE("the agent's data files state only what differs from the code's defaults", "[defaults]") {
  const DataCopy copy;
  {
    const std::string path = FETCHWORLD_AGENT_DATA_DIR "/agent.json";
    const nlohmann::json doc = ConfigReader::loadFile(path);
    const std::string full = printed(agent::AgentConfig::load(path));
    std::vector<std::string> sections = {""};
    for (const auto& [key, value] : doc.items()) {
      if (value.is_object()) sections.push_back(key);
    }
    const auto keys = restated(doc, sections, [&](auto& a) {
      return printed(agent::AgentConfig::load(copy.write("agent.json", a))) == full;
    });
    CHECK(keys == std::vector<std::string>{});
  }
  {
    const std::string path = FETCHWORLD_AGENT_DATA_DIR "/miner.json";
    const nlohmann::json doc = ConfigReader::loadFile(path);
    const agent::MinerOptions full = agent::MinerOptions::load(path);
    const auto keys = restated(
        doc, {""}, [&](auto& m) { return agent::MinerOptions::parse(m.dump(), path) == full; });
    CHECK(keys == std::vector<std::string>{});
  }
  for (const char* name : {"q-learning.json", "random.json"}) {
    const std::string path = std::string(FETCHWORLD_AGENT_DATA_DIR "/") + name;
    const nlohmann::json doc = ConfigReader::loadFile(path);
    const auto full = agent::BaselineConfig::load(path);
    const auto keys = restated(doc, {"", "q_learning"}, [&](auto& b) {
      const auto c = agent::BaselineConfig::load(copy.write(name, b));
      const auto& q = c.q_learning;
      const auto& fq = full.q_learning;
      return c.learner == full.learner && c.decision_period == full.decision_period &&
             c.action_timeout == full.action_timeout && c.word_memory == full.word_memory &&
             q.alpha == fq.alpha && q.gamma == fq.gamma && q.epsilon == fq.epsilon &&
             q.initial_value == fq.initial_value;
    });
    INFO(path);
    CHECK(keys == std::vector<std::string>{});
  }
}

TEST_CASE("the check finds a restated default", "[defaults]") {
  // (So that the two above can fail: a world with the default step in it.)
  nlohmann::json doc = ConfigReader::loadFile(FETCHWORLD_WORLDS_DIR "/fetch-room.json");
  doc["physics"]["step"] = 0.01;
  doc["physics"]["gravity"] = {0, 0, -3.7};
  const sim::WorldSpec full = sim::WorldSpec::parse(doc.dump(), "w.json");
  const auto keys = restated(doc, {"physics"}, [&](auto& w) {
    return sim::WorldSpec::parse(w.dump(), "w.json").physics == full.physics;
  });
  CHECK(keys == std::vector<std::string>{"physics.step"});
}
