#include "teacher/Curriculum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/ConfigReader.h"

namespace fetchworld::teacher {
namespace {

// [x, y] on the floor, finite.
Eigen::Vector2d point2(const ConfigReader& r, const nlohmann::json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      !std::isfinite(v[0].get<double>()) || !std::isfinite(v[1].get<double>())) {
    r.fail(field, "expected [x, y] in metres");
  }
  return {v[0].get<double>(), v[1].get<double>()};
}

Region region(const ConfigReader& r, const std::string& key) {
  const nlohmann::json& v = r.json().at(key);
  if (!v.is_array() || v.size() != 2) r.fail(key, "expected [[x0, y0], [x1, y1]]");
  Region out{point2(r, v[0], key + "[0]"), point2(r, v[1], key + "[1]")};
  if (!(out.low.array() <= out.high.array()).all()) {
    r.fail(key, "expected the first corner's x and y at most the second's");
  }
  return out;
}

std::vector<std::string> names(const ConfigReader& r, const std::string& key) {
  const nlohmann::json& v = r.json().at(key);
  std::vector<std::string> out;
  if (v.is_string()) {
    out.push_back(v.get<std::string>());
  } else if (v.is_array()) {
    for (const auto& n : v) {
      if (!n.is_string() || n.get<std::string>().empty()) r.fail(key, "expected names");
      out.push_back(n.get<std::string>());
    }
  } else {
    r.fail(key, "expected a name or an array of names");
  }
  return out;
}

void parseThrow(const ConfigReader& t, Setup& s) {
  t.allowOnly({"objects", "all", "speed", "yaw_spread", "elevation", "aim"});
  if (t.has("objects")) s.throw_objects = names(t, "objects");
  s.throw_all = t.boolean("all", s.throw_all);
  if (t.has("speed")) {
    const auto& v = t.json().at("speed");
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
        !(v[0].get<double>() > 0) || v[0].get<double>() > v[1].get<double>() ||
        v[1].get<double>() > 30) {
      t.fail("speed", "expected [low, high] with 0 < low <= high <= 30 m/s");
    }
    s.speed_min = v[0].get<double>();
    s.speed_max = v[1].get<double>();
  }
  s.yaw_spread = t.number("yaw_spread", s.yaw_spread);
  if (!(s.yaw_spread >= 0 && s.yaw_spread <= M_PI))
    t.fail("yaw_spread", "expected 0 to pi radians");
  s.elevation = t.number("elevation", s.elevation);
  if (!(std::abs(s.elevation) <= 10)) t.fail("elevation", "expected -10 to 10");
  if (t.has("aim")) s.aim_at_centre = t.choice("aim", {"facing", "centre"}) == "centre";
}

// "order": ["say", "wait 2", "throw"]: each action once at most.
std::vector<SetupStep> parseOrder(const ConfigReader& r, const std::string& key) {
  const nlohmann::json& v = r.json().at(key);
  if (!v.is_array()) r.fail(key, "expected an array such as [\"say\", \"wait 2\", \"throw\"]");
  static const std::pair<const char*, SetupStep::Kind> kActions[] = {
      {"teacher", SetupStep::Kind::kTeacher},
      {"place", SetupStep::Kind::kPlace},
      {"throw", SetupStep::Kind::kThrow},
      {"say", SetupStep::Kind::kSay}};
  std::vector<SetupStep> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string field = key + "[" + std::to_string(i) + "]";
    const std::string text = v[i].is_string() ? v[i].get<std::string>() : "";
    SetupStep step;
    bool known = false;
    for (const auto& action : kActions) {
      if (text != action.first) continue;
      step.kind = action.second;
      known = true;
      if (std::any_of(out.begin(), out.end(),
                      [&](const SetupStep& o) { return o.kind == action.second; }))
        r.fail(field, "'" + text + "' comes once");
    }
    if (!known && text.rfind("wait ", 0) == 0) {
      std::size_t used = 0;
      try {
        step.seconds = std::stod(text.substr(5), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      known = used == text.size() - 5 && step.seconds > 0 && step.seconds <= 600;
    }
    if (!known) {
      r.fail(field, "expected teacher, place, throw, say or 'wait SECONDS' (0 to 600), got " +
                        v[i].dump());
    }
    out.push_back(step);
  }
  return out;
}

// Only the fields `r` names change `base`: a stage's setup overrides the curriculum's.
Setup parseSetup(const ConfigReader& r, Setup s) {
  r.allowOnly({"throw", "place", "teacher", "cues", "cue_schedule", "order", "show_seconds"});
  if (auto t = r.optionalChild("throw")) parseThrow(*t, s);
  if (r.has("place")) {
    s.placements.clear();
    for (const ConfigReader& p : r.array("place")) {
      p.allowOnly({"object", "region", "behind", "seen"});
      Placement placement;
      if (!p.has("object")) p.fail("object", "expected the object (or objects) to place");
      placement.objects = names(p, "object");
      if (p.has("region") == p.has("behind")) {
        p.fail("region", "expected either 'region' or 'behind'");
      }
      if (p.has("region")) placement.region = region(p, "region");
      if (p.has("behind")) placement.behind = names(p, "behind");
      placement.seen = p.boolean("seen", placement.seen);
      s.placements.push_back(std::move(placement));
    }
  }
  if (auto t = r.optionalChild("teacher")) {
    t->allowOnly({"region"});
    if (t->has("region")) s.teacher_region = region(*t, "region");
  }
  if (r.has("cues")) {
    s.cues.clear();
    const auto& v = r.json().at("cues");
    if (!v.is_array()) r.fail("cues", "expected an array of cues");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string field = "cues[" + std::to_string(i) + "]";
      Cue cue;
      if (v[i].is_string()) {
        cue.say = v[i].get<std::string>();
      } else {
        const ConfigReader c(v[i], r.file(), r.fieldName(field));
        c.allowOnly({"say", "target"});
        cue.say = c.string("say");
        cue.target = c.string("target", "");
      }
      if (cue.say.empty()) r.fail(field, "expected words to say");
      s.cues.push_back(std::move(cue));
    }
  }
  if (r.has("cue_schedule")) {
    s.balanced_cues = r.choice("cue_schedule", {"random", "balanced"}) == "balanced";
  }
  if (r.has("order")) s.order = parseOrder(r, "order");
  s.show_seconds = r.number("show_seconds", s.show_seconds);
  if (!(s.show_seconds >= 0 && s.show_seconds <= 60)) {
    r.fail("show_seconds", "expected 0 to 60 seconds");
  }
  return s;
}

Criterion parseCriterion(const ConfigReader& k, Criterion c) {
  k.allowOnly({"successes", "of_last", "per_cue"});
  c.per_cue = k.boolean("per_cue", c.per_cue);
  c.successes = static_cast<int>(k.whole("successes", c.successes, 1, 1000000));
  c.of_last = static_cast<int>(k.whole("of_last", c.of_last, 1, 1000000));
  if (c.successes > c.of_last) k.fail("successes", "expected 1 <= successes <= of_last");
  return c;
}

std::vector<Condition> parseSteps(const ConfigReader& r, const std::string& key,
                                  const Curriculum& c) {
  const auto& seq = r.json().at(key);
  if (!seq.is_array() || seq.empty()) r.fail(key, "expected a non-empty array of steps");
  std::vector<Condition> out;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string field = key + "[" + std::to_string(i) + "]";
    if (!seq[i].is_string()) r.fail(field, "expected a string");
    try {
      out.push_back(Condition::parse(seq[i].get<std::string>()));
    } catch (const std::invalid_argument& e) {
      r.fail(field, e.what());
    }
    for (const Target* t : out.back().everyTarget()) {
      for (const std::string& a : t->attributes) {
        if (!c.attributes.count(a)) r.fail(field, "no attribute '" + a + "' in 'attributes'");
      }
    }
  }
  return out;
}

Attribute parseAttribute(const ConfigReader& r) {
  r.allowOnly({"shape", "colour", "colour_tolerance", "size"});
  Attribute a;
  if (r.has("shape")) a.shape = r.choice("shape", {"sphere", "box", "cylinder"});
  if (r.has("colour")) {
    const Eigen::Vector3d rgb = r.vec3("colour");
    if (!((rgb.array() >= 0).all() && (rgb.array() <= 1).all())) {
      r.fail("colour", "expected [r, g, b] from 0 to 1");
    }
    a.colour = rgb;
  }
  a.colour_tolerance = r.number("colour_tolerance", a.colour_tolerance);
  if (!(a.colour_tolerance > 0)) r.fail("colour_tolerance", "expected a positive number");
  if (r.has("size")) {
    const auto& v = r.json().at("size");
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
        !(v[0].get<double>() >= 0) || !(v[0].get<double>() <= v[1].get<double>())) {
      r.fail("size", "expected [low, high] metres with 0 <= low <= high");
    }
    a.size_min = v[0].get<double>();
    a.size_max = v[1].get<double>();
  }
  return a;
}

}  // namespace

void Curriculum::checkNames(const std::set<std::string>& known) const {
  auto check = [&](const std::string& name, const std::string& field) {
    if (name.empty() || known.count(name) || places.count(name)) return;
    throw ConfigError(source, field, "no object, avatar or place '" + name + "' in this world");
  };
  auto checkSetup = [&](const Setup& s, const std::string& at) {
    for (const auto& o : s.throw_objects) check(o, at + "throw.objects");
    for (std::size_t i = 0; i < s.placements.size(); ++i) {
      const std::string f = at + "place[" + std::to_string(i) + "]";
      for (const auto& o : s.placements[i].objects) check(o, f + ".object");
      for (const auto& h : s.placements[i].behind) check(h, f + ".behind");
    }
    for (std::size_t i = 0; i < s.cues.size(); ++i) {
      check(s.cues[i].target, at + "cues[" + std::to_string(i) + "].target");
    }
  };
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const std::string at = "stages[" + std::to_string(i) + "].";
    checkSetup(stages[i].setup, at + "setup.");
    for (std::size_t r = 0; r < stages[i].rewards.size(); ++r) {
      const auto& when = stages[i].rewards[r].when;
      for (std::size_t k = 0; k < when.size(); ++k) {
        for (const Target* t : when[k].everyTarget()) {
          if (t->kind == Target::Kind::kNamed) {
            check(t->name,
                  at + "rewards[" + std::to_string(r) + "].when[" + std::to_string(k) + "]");
          }
        }
      }
    }
  }
}

int Curriculum::floor() const {
  int n = 0;
  for (std::size_t i = 0; i + 1 < stages.size(); ++i) {
    n += stages[i].until ? std::min(stages[i].episodes, stages[i].until->of_last)
                         : stages[i].episodes;
  }
  return n + criterion.of_last;
}

Curriculum Curriculum::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  // object, cue and throw are the first curricula's short forms of setup's throw and cues.
  r.allowOnly({"comment", "seed", "episode_timeout", "near_radius", "moving_speed", "places",
               "attributes", "setup", "stages", "criterion", "object", "cue", "throw"});
  Curriculum c;
  c.source = source;
  // Up to 2^53: every such seed is exact in JSON's doubles.
  c.seed = static_cast<std::uint64_t>(r.whole("seed", 1, 0, std::int64_t{1} << 53));
  c.episode_timeout = r.number("episode_timeout", c.episode_timeout);
  if (!(c.episode_timeout > 0 && c.episode_timeout <= 1e6)) {
    r.fail("episode_timeout", "expected a positive number of seconds");
  }
  c.moving_speed = r.number("moving_speed", c.moving_speed);
  if (!(c.moving_speed > 0)) r.fail("moving_speed", "expected a positive number");
  c.near_radius = r.number("near_radius", c.near_radius);
  if (!(c.near_radius > 0 && c.near_radius <= 1000)) {
    r.fail("near_radius", "expected a positive number");
  }
  if (auto p = r.optionalChild("places")) {
    for (const auto& [name, v] : p->json().items()) c.places[name] = point2(*p, v, name);
  }
  if (auto a = r.optionalChild("attributes")) {
    for (const auto& [name, v] : a->json().items()) {
      if (!v.is_object()) a->fail(name, "expected an object");
      c.attributes[name] = parseAttribute(a->child(name));
    }
  }
  Setup base;
  if (r.has("object")) base.throw_objects = {r.string("object")};
  if (auto t = r.optionalChild("throw")) parseThrow(*t, base);
  if (r.has("cue")) base.cues = {Cue{r.string("cue"), ""}};
  if (auto s = r.optionalChild("setup")) {
    if (r.has("object") || r.has("throw") || r.has("cue")) {
      r.fail("setup", "expected either 'setup' or the short forms 'object', 'throw' and 'cue'");
    }
    base = parseSetup(*s, base);
  }
  for (const ConfigReader& s : r.array("stages")) {
    s.allowOnly(
        {"name", "episodes", "until", "implication", "rewards", "setup", "sequence", "reward"});
    Stage stage;
    stage.name = s.string("name");
    stage.episodes = static_cast<int>(s.whole("episodes", 1, 1000000));
    if (auto u = s.optionalChild("until")) stage.until = parseCriterion(*u, Criterion{});
    stage.implication = s.string("implication", "");
    // "sequence" and "reward": the short form of one rewarded sequence.
    if (s.has("sequence") == s.has("rewards")) {
      s.fail("rewards", "expected either 'rewards' or 'sequence'");
    }
    if (s.has("sequence")) {
      RewardRule rule;
      rule.when = parseSteps(s, "sequence", c);
      rule.value = s.number("reward", 1.0);
      rule.ends_episode = rule.value > 0;
      stage.rewards.push_back(std::move(rule));
    } else {
      if (s.has("reward")) s.fail("reward", "expected each rule's 'value' in 'rewards'");
      for (const ConfigReader& w : s.array("rewards")) {
        w.allowOnly({"when", "value", "ends_episode"});
        RewardRule rule;
        if (!w.has("when")) w.fail("when", "expected the rule's steps");
        rule.when = parseSteps(w, "when", c);
        rule.value = w.number("value", rule.value);
        if (!(std::abs(rule.value) <= 1000)) w.fail("value", "expected -1000 to 1000");
        rule.ends_episode = w.boolean("ends_episode", rule.value > 0);
        stage.rewards.push_back(std::move(rule));
      }
      if (stage.rewards.empty()) s.fail("rewards", "expected at least one rule");
    }
    stage.setup = s.has("setup") ? parseSetup(s.child("setup"), base) : base;
    bool cued = false, targeted = false;
    for (const auto& rule : stage.rewards) {
      for (const auto& step : rule.when) {
        for (const Target* t : step.everyTarget()) cued = cued || t->kind == Target::Kind::kCued;
      }
    }
    for (const auto& cue : stage.setup.cues) targeted = targeted || !cue.target.empty();
    if (cued && !targeted) {
      s.fail("rewards", "a step names 'cued' but no cue of the stage's setup has a target");
    }
    c.stages.push_back(std::move(stage));
  }
  if (c.stages.empty()) r.fail("stages", "expected at least one stage");
  if (auto k = r.optionalChild("criterion")) c.criterion = parseCriterion(*k, c.criterion);
  return c;
}

Curriculum Curriculum::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

}  // namespace fetchworld::teacher
