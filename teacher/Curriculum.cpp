#include "teacher/Curriculum.h"

#include <sstream>

#include "common/ConfigReader.h"

namespace fetchworld::teacher {
namespace {

StageStep parseStep(const std::string& text, const ConfigReader& r, const std::string& field) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  StageStep step;
  step.text = text;
  if (words.size() == 2 && words[0] == "holding") {
    step.kind = StageStep::Kind::kHolding;
    step.target = words[1];
  } else if (words.size() == 3 && words[0] == "done" &&
             (words[1] == "goto" || words[1] == "lift" || words[1] == "drop")) {
    step.kind = words[1] == "goto"   ? StageStep::Kind::kDoneGoto
                : words[1] == "lift" ? StageStep::Kind::kDoneLift
                                     : StageStep::Kind::kDoneDrop;
    step.target = words[2];
  } else {
    r.fail(field, "expected 'holding X', 'done goto X', 'done lift X' or 'done drop X', got '" +
                      text + "'");
  }
  return step;
}

}  // namespace

Curriculum Curriculum::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  r.allowOnly({"comment", "object", "cue", "seed", "throw", "episode_timeout", "near_radius",
               "stages", "criterion"});
  Curriculum c;
  c.object = r.string("object", c.object);
  c.cue = r.string("cue", c.cue);
  // Up to 2^53: every such seed is exact in JSON's doubles.
  c.seed = static_cast<std::uint64_t>(r.whole("seed", 1, 0, std::int64_t{1} << 53));
  if (auto t = r.optionalChild("throw")) {
    t->allowOnly({"speed", "yaw_spread", "elevation"});
    if (t->has("speed")) {
      const auto& v = t->json().at("speed");
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
          !(v[0].get<double>() > 0) || v[0].get<double>() > v[1].get<double>() ||
          v[1].get<double>() > 30) {
        t->fail("speed", "expected [low, high] with 0 < low <= high <= 30 m/s");
      }
      c.speed_min = v[0].get<double>();
      c.speed_max = v[1].get<double>();
    }
    c.yaw_spread = t->number("yaw_spread", c.yaw_spread);
    c.elevation = t->number("elevation", c.elevation);
  }
  c.episode_timeout = r.number("episode_timeout", c.episode_timeout);
  if (!(c.episode_timeout > 0)) r.fail("episode_timeout", "expected a positive number of seconds");
  c.near_radius = r.number("near_radius", c.near_radius);
  if (!(c.near_radius > 0)) r.fail("near_radius", "expected a positive number");
  for (const ConfigReader& s : r.array("stages")) {
    s.allowOnly({"name", "episodes", "reward", "implication", "sequence"});
    Stage stage;
    stage.name = s.string("name");
    stage.episodes = static_cast<int>(s.whole("episodes", 1, 1000000));
    stage.reward = s.number("reward", stage.reward);
    stage.implication = s.string("implication", "");
    if (!s.has("sequence") || !s.json().at("sequence").is_array() ||
        s.json().at("sequence").empty()) {
      s.fail("sequence", "expected a non-empty array of steps");
    }
    const auto& seq = s.json().at("sequence");
    for (std::size_t i = 0; i < seq.size(); ++i) {
      const std::string field = "sequence[" + std::to_string(i) + "]";
      if (!seq[i].is_string()) s.fail(field, "expected a string");
      stage.sequence.push_back(parseStep(seq[i].get<std::string>(), s, field));
    }
    c.stages.push_back(std::move(stage));
  }
  if (c.stages.empty()) r.fail("stages", "expected at least one stage");
  if (auto k = r.optionalChild("criterion")) {
    k->allowOnly({"successes", "of_last"});
    c.criterion_successes =
        static_cast<int>(k->whole("successes", c.criterion_successes, 1, 1000000));
    c.criterion_window = static_cast<int>(k->whole("of_last", c.criterion_window, 1, 1000000));
    if (c.criterion_window < 1 || c.criterion_successes < 1 ||
        c.criterion_successes > c.criterion_window) {
      k->fail("successes", "expected 1 <= successes <= of_last");
    }
  }
  return c;
}

Curriculum Curriculum::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

}  // namespace fetchworld::teacher
