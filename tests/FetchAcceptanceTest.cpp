// Acceptance of the whole fetch experiment with real processes: simserver and
// agentd run as separate processes on loopback, the teacher runs a curriculum
// in this process through a real client. Each run starts from an empty
// AtomSpace unless it says --load. These tests take minutes, so their names
// start with "acceptance:" and the sanitizer build leaves them out (see
// scripts/test); the stage-1 learning test covers the same code there.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ChildProcess.h"
#include "ServerProcess.h"
#include "TestPaths.h"
#include "agent/atoms/Atomese.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "common/Client.h"
#include "teacher/TeacherBot.h"

using namespace fetchworld;
using namespace std::chrono_literals;

namespace {

std::string tempPath(const std::string& what) {
  return "/tmp/fetchworld-acceptance-" + std::to_string(getpid()) + "-" + what;
}

struct Setting {
  std::string world;  // empty: the default fetch room
  std::string curriculum = FETCHWORLD_CURRICULA_DIR "/fetch.json";
};

// A world server in lockstep at full speed, waiting for the agent and the teacher.
test::ServerProcess startServer(const Setting& setting, int seed) {
  std::vector<std::string> args = {"--lockstep",         "--speed",        "max", "--seed",
                                   std::to_string(seed), "--wait-clients", "2"};
  if (!setting.world.empty()) {
    args.push_back("--world");
    args.push_back(setting.world);
  }
  return test::ServerProcess(args);
}

std::vector<std::string> agentArgs(const test::ServerProcess& server, int seed,
                                   const std::string& kb, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {FETCHWORLD_AGENTD_EXE,
                                   "--port",
                                   std::to_string(server.port()),
                                   "--seed",
                                   std::to_string(seed),
                                   "--save",
                                   kb};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// The teacher, joined to `server`, running `curriculum`.
struct Teacher {
  Client link;
  std::unique_ptr<teacher::TeacherBot> bot;

  Teacher(const test::ServerProcess& server, teacher::Curriculum curriculum) {
    link.connect("127.0.0.1", server.port());
    const wire::Welcome welcome = link.hello(wire::ROLE_TEACHER, "acceptance-teacher");
    std::string dog;
    for (const auto& a : welcome.world().avatars()) {
      if (a.role() == wire::ROLE_AGENT) dog = a.name();
    }
    bot = std::make_unique<teacher::TeacherBot>(std::move(curriculum), welcome.avatar(), dog);
  }
  // One frame; false when the server went quiet.
  bool step(double* time = nullptr) {
    auto env = link.receive(30000ms);
    if (!env) return false;
    if (env->has_percept()) {
      if (time) *time = env->percept().time();
      bot->onPercept(env->percept(), link);
    }
    return true;
  }
  void runToEnd() {
    while (!bot->finished()) REQUIRE(step());
    // A second more, as teacher-bot does, so that the agent perceives the last reward.
    for (int frames = 0; frames < 10; ++frames) REQUIRE(step());
  }
  int successes() const {
    int n = 0;
    for (const auto& e : bot->episodes()) n += e.success;
    return n;
  }
};

teacher::Curriculum curriculumFor(const Setting& setting, int seed) {
  teacher::Curriculum c = teacher::Curriculum::load(setting.curriculum);
  c.seed = static_cast<std::uint64_t>(seed);
  return c;
}

// The plan the saved knowledge gives from nothing (no current facts), its
// steps as "action argument", and the implication it rests on.
struct LearnedPlan {
  std::vector<std::string> steps;
  std::string implication;
  double strength = 0;
  std::string trajectory;
};

LearnedPlan learnedPlan(const std::string& kb, const std::string& facts = "") {
  agent::AtomSpace space;
  agent::loadAtomeseFile(space, kb);
  const agent::Handle goal =
      agent::readAtomese(space, "(EvaluationLink (PredicateNode \"Reward\"))", "goal").at(0);
  agent::pln::ChainerOptions o;
  o.require_action = true;
  o.max_seconds = 1e9;
  // What holds now, with the truth value the agent's perception gives it.
  if (!facts.empty()) {
    for (agent::Handle f : agent::readAtomese(space, facts, "facts")) {
      o.context.facts.insert_or_assign(f, agent::TruthValue(1.0, 0.9));
    }
  }
  agent::pln::BackwardChainer chainer(space, o);
  const agent::pln::ProofTree proof = chainer.prove(goal);
  LearnedPlan plan;
  if (!proof.found) return plan;
  for (const auto& s : agent::pln::schematize(space, proof).steps) {
    std::string step = s.action;
    for (const auto& a : s.arguments) step += " " + a;
    plan.steps.push_back(step);
  }
  const auto& root = proof.rootNode();
  if (!root.premises.empty()) {
    const agent::Handle h = proof.nodes[root.premises.front()].atom;
    plan.implication = agent::pln::shorthand(space, h);
    plan.strength = space.truthValue(h).strength();
  }
  std::ostringstream text;
  agent::pln::writeTrajectory(space, proof, text);
  plan.trajectory = text.str();
  return plan;
}

// Trains from an empty AtomSpace to the end of the curriculum; the knowledge
// is left in `kb`.
void train(const Setting& setting, int seed, const std::string& kb) {
  std::remove(kb.c_str());
  auto server = startServer(setting, seed);
  test::ChildProcess agent(agentArgs(server, seed, kb));
  Teacher teacher(server, curriculumFor(setting, seed));
  teacher.runToEnd();
  INFO("seed " << seed << ": " << teacher.bot->progressLine());
  CHECK(teacher.bot->criterionMet());
  REQUIRE(agent.stop() == 0);
}

// What the knowledge says to do from nothing is the paper's plan: goto X,
// lift X, goto T, drop X, resting on PredImp(SeqAnd(holding X, near(me, T),
// try drop X), Reward) of strength at least 0.8. Seeds 1 and 4 must give
// exactly these four steps, seed 2 them as the last four of five; in the stick
// room 4 of 5 seeds put a goto first, so there the steps are checked as the
// last four of at most five.
void checkFetchPlan(const std::string& kb, const std::string& object, bool exactly) {
  const LearnedPlan plan = learnedPlan(kb);
  INFO("learned plan rests on " << plan.implication << " " << plan.strength << "\n"
                                << plan.trajectory);
  const std::string x = object + "-1";
  const std::vector<std::string> fetch = {"goto " + x, "lift " + x, "goto person-1", "drop " + x};
  REQUIRE(plan.steps.size() >= fetch.size());
  CHECK(plan.steps.size() <= fetch.size() + (exactly ? 0 : 1));
  CHECK(std::equal(fetch.begin(), fetch.end(), plan.steps.end() - 4));
  CHECK(plan.implication ==
        "PredImp(SeqAnd(holding " + x + ", near(me, person-1), try drop " + x + "), Reward)");
  CHECK(plan.strength >= 0.8);
}

}  // namespace

TEST_CASE("acceptance: from an empty AtomSpace the agent learns to fetch, for three seeds",
          "[acceptance][learning]") {
  // Measured (scripts/bench-learning 1..10): all 10 seeds meet the criterion, in 15
  // or 16 episodes, and the knowledge of each gives the paper's plan from nothing.
  for (int seed : {1, 2, 3}) {
    const std::string kb = tempPath("seed" + std::to_string(seed) + ".scm");
    train({}, seed, kb);
    INFO("seed " << seed);
    // Seed 2's lift rests on near(me, crate-1) as well since gotos to the
    // teacher end face to face: a goto crate-1 comes first.
    checkFetchPlan(kb, "ball", seed != 2);
    std::remove(kb.c_str());
  }
}

TEST_CASE("acceptance: a stick thrown in another room, the teacher elsewhere, is learned too",
          "[acceptance][learning]") {
  const Setting stick{FETCHWORLD_WORLDS_DIR "/stick-room.json",
                      FETCHWORLD_CURRICULA_DIR "/fetch-stick.json"};
  const std::string kb = tempPath("stick.scm");
  train(stick, 1, kb);
  checkFetchPlan(kb, "stick", false);
  std::remove(kb.c_str());
}

// A task of the suite (teacher/curricula/suite.json) trained for `seed`; its
// saved knowledge (the caller removes the file).
std::string trainTaskKb(const std::string& world, const std::string& curriculum, int seed,
                        std::vector<teacher::EpisodeRecord>* episodes = nullptr) {
  const Setting setting{std::string(FETCHWORLD_WORLDS_DIR "/") + world,
                        std::string(FETCHWORLD_CURRICULA_DIR "/") + curriculum};
  const std::string kb = tempPath(curriculum + std::to_string(seed) + ".scm");
  std::remove(kb.c_str());
  auto server = startServer(setting, seed);
  test::ChildProcess agent(agentArgs(server, seed, kb));
  Teacher teacher(server, curriculumFor(setting, seed));
  teacher.runToEnd();
  INFO(curriculum << " seed " << seed << ": " << teacher.bot->progressLine());
  CHECK(teacher.bot->criterionMet());
  REQUIRE(agent.stop() == 0);
  if (episodes) *episodes = teacher.bot->episodes();
  return kb;
}

// The same, and the plan its knowledge gives from nothing (or from `facts`).
LearnedPlan trainTask(const std::string& world, const std::string& curriculum, int seed,
                      std::vector<teacher::EpisodeRecord>* episodes = nullptr,
                      const std::string& facts = "") {
  const std::string kb = trainTaskKb(world, curriculum, seed, episodes);
  LearnedPlan plan = learnedPlan(kb, facts);
  std::remove(kb.c_str());
  return plan;
}

TEST_CASE("acceptance: sit on command is learned: the word, then sitting",
          "[acceptance][learning]") {
  for (int seed : {1, 2, 3}) {
    // Once the word is heard, the plan is to sit.
    const LearnedPlan plan =
        trainTask("fetch-room.json", "sit-on-command.json", seed, nullptr,
                  "(EvaluationLink (PredicateNode \"TeacherSay\") (ConceptNode \"sit\"))");
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    CHECK(plan.steps == std::vector<std::string>{"sit"});
  }
}

TEST_CASE("acceptance: stay on command: after the word the body keeps still, whatever is about",
          "[acceptance][learning]") {
  // Keeping still for 3 s after "stay" is rewarded, moving punished. What
  // is learned is that the body's own motion is punished (not a goto to
  // one object), so no goto to anything is tried after the word: the
  // criterion within a few episodes of the floor.
  for (int seed : {1, 2, 7}) {
    std::vector<teacher::EpisodeRecord> episodes;
    const std::string kb = trainTaskKb("fetch-room.json", "stay-on-command.json", seed, &episodes);
    agent::AtomSpace space;
    agent::loadAtomeseFile(space, kb);
    std::remove(kb.c_str());
    bool motion_punished = false;
    for (agent::Handle h : space.ofType(agent::AtomType::kPredictiveImplicationLink)) {
      const std::string text = agent::pln::shorthand(space, h);
      if (text.find("walking me") != std::string::npos &&
          text.find(", Punishment)") != std::string::npos && space.truthValue(h).strength() > 0.8) {
        motion_punished = true;
      }
    }
    INFO("seed " << seed);
    CHECK(motion_punished);
    CHECK(episodes.size() <= 20);
    // Of the last ten episodes (the criterion's), at most one punished.
    int late = 0;
    for (std::size_t i = episodes.size() >= 10 ? episodes.size() - 10 : 0; i < episodes.size(); ++i)
      late += episodes[i].punishments;
    CHECK(late <= 1);
  }
}

TEST_CASE("acceptance: punished barking stops while coming when called is learned",
          "[acceptance][learning]") {
  for (int seed : {1, 2, 3}) {
    std::vector<teacher::EpisodeRecord> episodes;
    const LearnedPlan plan = trainTask("fetch-room.json", "avoid-barking.json", seed, &episodes);
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    // Going to the teacher, from where the episode leaves the agent (by a
    // landmark, maybe, or with something in its mouth: seed 2 fetches the can
    // first, since each time it came with the can it was rewarded too).
    REQUIRE_FALSE(plan.steps.empty());
    CHECK(plan.steps.size() <= 3);
    CHECK(plan.steps.back() == "goto person-1");
    for (const auto& step : plan.steps) CHECK(step != "bark");
    // It barked at first and was punished; by the end it no longer does.
    int punished = 0, late = 0;
    for (std::size_t i = 0; i < episodes.size(); ++i) {
      punished += episodes[i].punishments;
      if (i + 5 >= episodes.size()) late += episodes[i].punishments;
    }
    CHECK(punished > 0);
    CHECK(late == 0);
  }
}

// The plan ends in a fetch of a `prefix` object to the teacher: lift it, go to
// the teacher, drop it.
void checkFetchOfA(const LearnedPlan& plan, const std::string& prefix) {
  REQUIRE(plan.steps.size() >= 4);
  const std::string& lifted = plan.steps[plan.steps.size() - 3];
  CHECK(lifted.rfind("lift " + prefix, 0) == 0);
  CHECK(plan.steps.back() == "drop " + lifted.substr(5));
  CHECK(plan.steps[plan.steps.size() - 2] == "goto person-1");
}

TEST_CASE(
    "acceptance: of two balls thrown, the rewarded colour is fetched and the punished one left",
    "[acceptance][learning]") {
  for (int seed : {1, 2, 3}) {
    std::vector<teacher::EpisodeRecord> episodes;
    const LearnedPlan plan =
        trainTask("two-balls.json", "colour-discrimination.json", seed, &episodes);
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    checkFetchOfA(plan, "ball-");
  }
}

TEST_CASE(
    "acceptance: of a red ball and a red block thrown, the round one is fetched and the angular "
    "one left",
    "[acceptance][learning]") {
  // Only shape tells them apart: recognition keeps each one's name by its kind.
  for (int seed : {1, 2, 3}) {
    const LearnedPlan plan = trainTask("ball-and-block.json", "shape-discrimination.json", seed);
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    checkFetchOfA(plan, "ball-");
    for (const auto& step : plan.steps) CHECK(step.find("block-") == std::string::npos);
  }
}

TEST_CASE("acceptance: A-not-B: the ball hidden behind crate B is found, not looked for at A",
          "[acceptance][learning]") {
  // Measured (scripts/bench-learning --suite, seeds 1 to 10): 10 of 10 meet the criterion
  // (every seed in 15 episodes).
  for (int seed : {3, 4, 9}) {
    std::vector<teacher::EpisodeRecord> episodes;
    const LearnedPlan plan = trainTask("two-crates.json", "a-not-b.json", seed, &episodes);
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    // The plan goes for the ball: to it (which looks for it), or lifts it.
    REQUIRE_FALSE(plan.steps.empty());
    CHECK((plan.steps.back() == "goto ball-1" || plan.steps.back() == "lift ball-1"));
    CHECK(plan.implication.find("ball-1") != std::string::npos);
    CHECK(plan.implication.find(", Reward)") != std::string::npos);
    // The criterion's episodes are all of the last stage: the ball behind B.
    REQUIRE(episodes.size() >= 10);
    CHECK(episodes.back().stage == "hidden at B");
  }
}

TEST_CASE("acceptance: an agent reloaded after training fetches in its first stage-2 episode",
          "[acceptance][learning]") {
  const std::string kb = tempPath("reload.scm");
  train({}, 1, kb);
  auto server = startServer({}, 7);
  test::ChildProcess agent(agentArgs(server, 7, kb + ".after", {"--load", kb}));
  teacher::Curriculum c = curriculumFor({}, 7);
  c.stages.erase(c.stages.begin());  // stage 2 only
  c.stages[0].episodes = 1;
  Teacher teacher(server, c);
  teacher.runToEnd();
  REQUIRE(teacher.bot->episodes().size() == 1);
  CHECK(teacher.bot->episodes()[0].success);
  CHECK(agent.stop() == 0);
  std::remove(kb.c_str());
  std::remove((kb + ".after").c_str());
}

TEST_CASE(
    "acceptance: an agent reloaded after fetch fetches a new ball, never seen, in its first "
    "episode",
    "[acceptance][learning]") {
  // Another colour, size and place: the agent names it anew (ball-2) and has
  // no knowledge of it but what it knows of balls.
  const Setting new_ball{FETCHWORLD_WORLDS_DIR "/new-ball-room.json"};
  const std::string kb = tempPath("kinds.scm");
  const std::string explained = tempPath("kinds-explain.txt");
  train({}, 1, kb);
  auto server = startServer(new_ball, 1);
  test::ChildProcess agent(
      agentArgs(server, 1, kb + ".after", {"--load", kb, "--explain", explained}));
  teacher::Curriculum c = curriculumFor(new_ball, 1);
  c.stages.erase(c.stages.begin());  // stage 2 only
  c.stages[0].episodes = 1;
  Teacher teacher(server, c);
  teacher.runToEnd();
  REQUIRE(agent.stop() == 0);
  REQUIRE(teacher.bot->episodes().size() == 1);
  CHECK(teacher.bot->episodes()[0].success);
  std::ifstream in(explained);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  INFO(text);
  // The kind-level implication it planned with, and the plan for the new ball.
  CHECK(text.find("PredImp(SeqAnd(holding $ball, near(me, $person), try drop $ball), Reward)") !=
        std::string::npos);
  CHECK(text.find("try lift ball-2") != std::string::npos);
  CHECK(text.find("try drop ball-2") != std::string::npos);
  for (const auto& f : {kb, kb + ".after", explained}) std::remove(f.c_str());
}

TEST_CASE("acceptance: an agent killed mid-episode resumes from its last save",
          "[acceptance][learning]") {
  const std::string kb = tempPath("killed.scm");
  std::remove(kb.c_str());
  const double save_period = 0.5;
  auto server = startServer({}, 2);
  auto first = std::make_unique<test::ChildProcess>(
      agentArgs(server, 2, kb, {"--save-period", std::to_string(save_period)}));
  teacher::Curriculum c = curriculumFor({}, 2);
  c.stages[0].episodes = 200;  // the restarted agent comes back in stage 1, whenever the kill falls
  Teacher teacher(server, c);
  // Into stage 1, once the agent has been rewarded a few times (so that there
  // is knowledge to lose), after a few saves (the period is wall time, and
  // lockstep runs far faster), in the middle of an episode.
  double now = 0;
  const auto start = std::chrono::steady_clock::now();
  while (teacher.successes() < 3 || std::chrono::steady_clock::now() - start <
                                        3 * std::chrono::duration<double>(save_period)) {
    REQUIRE(teacher.step(&now));
  }
  const std::size_t ended = teacher.bot->episodes().size();
  const double last_ended = now;
  while (now < last_ended + 4.0 && teacher.bot->episodes().size() == ended) {
    REQUIRE(teacher.step(&now));
  }
  first->kill9();
  first.reset();
  const std::time_t killed_at = std::time(nullptr);

  // The save is whole, and no older than a save period (and the clock's second).
  struct stat st {};
  REQUIRE(stat(kb.c_str(), &st) == 0);
  CHECK(killed_at - st.st_mtime <= static_cast<std::time_t>(save_period) + 1);
  agent::AtomSpace saved;
  REQUIRE_NOTHROW(agent::loadAtomeseFile(saved, kb));
  // What was learned before the last save is there.
  CHECK(!saved.ofType(agent::AtomType::kPredictiveImplicationLink).empty());

  // The world and the teacher carry on without the agent...
  const std::size_t episodes_before = teacher.bot->episodes().size();
  const double at_kill = now;
  for (int i = 0; i < 2000 && now < at_kill + 4.0; ++i) REQUIRE(teacher.step(&now));
  CHECK(now >= at_kill + 4.0);
  // ...and a new agent resumes from the save and is rewarded again.
  test::ChildProcess second(agentArgs(server, 2, kb, {"--load", kb}));
  const int successes_before = teacher.successes();
  while (teacher.bot->episodes().size() < episodes_before + 3) REQUIRE(teacher.step(&now));
  CHECK(teacher.successes() > successes_before);
  CHECK(second.stop() == 0);
  std::remove(kb.c_str());
}

TEST_CASE("acceptance: reversal: once the crate is rewarded instead, the ball is brought there",
          "[acceptance][learning]") {
  // Measured (scripts/run-learning, each seed): 26, 27 and 30 episodes.
  for (int seed : {4, 8, 10}) {
    std::vector<teacher::EpisodeRecord> episodes;
    const LearnedPlan plan = trainTask("fetch-room.json", "reversal.json", seed, &episodes);
    INFO("seed " << seed << ": " << plan.implication << "\n" << plan.trajectory);
    // The floor is 25 (5 + 10 + 10); within 10 more.
    CHECK(episodes.size() <= 35);
    REQUIRE(plan.steps.size() >= 2);
    CHECK(plan.steps[plan.steps.size() - 2] == "goto crate-1");
    CHECK(plan.steps.back() == "drop ball-1");
    CHECK(plan.implication.find("near(me, crate-1)") != std::string::npos);
  }
}

namespace {
// Where `step` first comes in the plan, after position `from` (the size when it does not).
std::size_t stepAt(const LearnedPlan& plan, const std::string& step, std::size_t from = 0) {
  auto it =
      std::find(plan.steps.begin() + static_cast<std::ptrdiff_t>(from), plan.steps.end(), step);
  return static_cast<std::size_t>(it - plan.steps.begin());
}
std::string stepsText(const LearnedPlan& plan) {
  std::string out;
  for (const auto& s : plan.steps) out += (out.empty() ? "" : ", ") + s;
  return out;
}
}  // namespace

// The knowledge of a chain is planned from where each part leaves the agent:
// from nothing, its first part; with the state it brings about, the next.
// (From nothing the chainer does not always plan the whole chain: the
// ExceptionRule weighs an implication's extra conditions against the present,
// and every case of the last part began by the place, where the agent is not now.)
std::string byFact(const std::string& thing, const std::string& other) {
  return "(EvaluationLink (PredicateNode \"by\") (ListLink (ConceptNode \"" + thing +
         "\") (ConceptNode \"" + other + "\")))";
}
std::string nearMe(const std::string& thing) {
  return "(EvaluationLink (PredicateNode \"near\") (ListLink (ConceptNode \"me\") (ConceptNode \"" +
         thing + "\")))";
}

// A chain of `curriculum` (floor 25): the ball brought to `place`, then
// `then`. From nothing the plan brings it there (and perhaps goes on with
// `then`); just after the drop, the ball by the place and the agent near
// both, the plan is `then`, resting on where the ball lies.
void checkBringThen(const std::string& curriculum, const std::string& place,
                    const std::string& then) {
  for (int seed : {1, 2, 3}) {
    INFO("seed " << seed);
    std::vector<teacher::EpisodeRecord> episodes;
    const std::string kb = trainTaskKb("fetch-room.json", curriculum, seed, &episodes);
    CHECK(episodes.size() <= 35);
    const LearnedPlan plan = learnedPlan(kb);
    INFO(stepsText(plan) << "\n" << plan.trajectory);
    const std::size_t lift = stepAt(plan, "lift ball-1");
    const std::size_t drop = stepAt(plan, "drop ball-1", stepAt(plan, "goto " + place, lift));
    REQUIRE(drop < plan.steps.size());
    if (drop + 1 < plan.steps.size()) CHECK(plan.steps.back() == then);
    const LearnedPlan after =
        learnedPlan(kb, byFact("ball-1", place) + nearMe(place) + nearMe("ball-1"));
    INFO(stepsText(after) << "\n" << after.trajectory);
    CHECK(after.steps == std::vector<std::string>{then});
    CHECK(after.implication.find("by(ball-1, " + place + ")") != std::string::npos);
    std::remove(kb.c_str());
  }
}

TEST_CASE("acceptance: put the ball by the crate, then come: where the ball lies decides",
          "[acceptance][learning]") {
  // The reward comes as the agent reaches the teacher; only where the ball
  // lies tells this from walking by the crate and on.
  checkBringThen("put-by-then-come.json", "crate-1", "goto person-1");
}

TEST_CASE("acceptance: fetch, then sit by the teacher: the sit where the ball was brought",
          "[acceptance][learning]") {
  checkBringThen("fetch-then-sit.json", "person-1", "sit");
}

TEST_CASE("acceptance: tidy up: both things brought to the crate, one relation after the other",
          "[acceptance][learning]") {
  // Carried to the crate is by it, for the teacher: the reward comes as the
  // second thing arrives there, in the agent's mouth or dropped, by the
  // crate or by the first thing, which lies by the crate.
  auto carriesToCrate = [](const LearnedPlan& plan, const std::string& thing,
                           const std::string& other) {
    const std::size_t lift = stepAt(plan, "lift " + thing), n = plan.steps.size();
    return lift < n &&
           (stepAt(plan, "goto crate-1", lift) < n || stepAt(plan, "goto " + other, lift) < n);
  };
  for (int seed : {1, 2, 3}) {
    INFO("seed " << seed);
    std::vector<teacher::EpisodeRecord> episodes;
    const std::string kb = trainTaskKb("fetch-room.json", "tidy-up.json", seed, &episodes);
    CHECK(episodes.size() <= 35);  // the floor is 25
    // From nothing: one to the crate, then the other.
    const LearnedPlan plan = learnedPlan(kb);
    INFO(stepsText(plan) << "\n" << plan.trajectory);
    CHECK(carriesToCrate(plan, "ball-1", "block-1"));
    CHECK(carriesToCrate(plan, "block-1", "ball-1"));
    CHECK(plan.implication.find("by(") != std::string::npos);
    CHECK(plan.implication.find(", crate-1)") != std::string::npos);
    std::remove(kb.c_str());
  }
}
