// Tests agent/mining/PatternMiner, the Context & Action => Goal miner, on
// scripted timelines (what held as an action began, the action, and what
// followed; a later action taking the credit; preconditions; what an action
// leaves as it was; fading evidence), on a planted pattern among noise and on
// pure noise; and MinerOptions on the data file and on bad files.
#include <catch2/catch.hpp>

#include <random>

#include "TestPaths.h"
#include "agent/events/EventStore.h"
#include "agent/mining/PatternMiner.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld::agent;

namespace {

struct Timeline {
  AtomSpace space;
  EventStore store;
  PatternMiner miner;

  explicit Timeline(MinerOptions o) : miner(space, store, std::move(o)) {}

  Handle state(const std::string& predicate, const std::string& argument) {
    return space.addLink(AtomType::kEvaluationLink,
                         {space.addNode(AtomType::kPredicateNode, predicate),
                          space.addNode(AtomType::kConceptNode, argument)});
  }
  Handle reward() {
    return space.addLink(AtomType::kEvaluationLink,
                         {space.addNode(AtomType::kPredicateNode, "Reward")});
  }
  Handle tryOf(const std::string& action, const std::string& object) {
    return space.addLink(AtomType::kEvaluationLink,
                         {space.addNode(AtomType::kPredicateNode, "try"),
                          space.addLink(AtomType::kExecutionLink,
                                        {space.addNode(AtomType::kGroundedSchemaNode, action),
                                         space.addNode(AtomType::kConceptNode, object)})});
  }
  // An action running from `start` for `seconds`, then the next frame.
  void act(Handle action, double start, double seconds = 0.1) {
    store.begin(action, start);
    miner.advance(start);
    store.end(action, start + seconds);
    miner.advance(start + seconds);
  }
  void instant(Handle h, double t) {
    store.instant(h, t);
    miner.advance(t);
  }
  // A state begins or ends at `t`, and the frame is processed.
  void begin(Handle h, double t) {
    store.begin(h, t);
    miner.advance(t);
  }
  void end(Handle h, double t) {
    store.end(h, t);
    miner.advance(t);
  }
  const MinedPattern* pattern(std::vector<Handle> elements, Handle target) const {
    return miner.find(elements, target);
  }
  std::string implications() {
    std::string out;
    for (Handle h : space.ofType(AtomType::kPredictiveImplicationLink)) {
      out += pln::shorthand(space, h) + " " + space.truthValue(h).toString() + "\n";
    }
    return out;
  }
};

MinerOptions schematic() {
  MinerOptions o;
  o.targets = {"Reward", "holding"};
  o.antecedents = {"try", "holding", "near"};
  o.actions = {"try"};
  o.min_count = 3;
  o.min_gain = 0.1;
  o.min_z = 0;
  o.min_lift = 0;
  o.latency = 0.1;
  // The timelines below were written against these: evidence that never
  // fades, and chance co-occurrence within 2 s.
  o.evidence_half_life = 0;
  o.max_gap = 2;
  return o;
}

// Rewards only, with the thresholds that make a pattern surprising.
MinerOptions surprising() {
  MinerOptions o = schematic();
  o.targets = {"Reward"};
  o.min_count = 10;
  o.min_z = 3;
  o.min_gain = 0.2;
  o.min_lift = 2;
  return o;
}

}  // namespace

TEST_CASE("a drop near T is rewarded only while holding X, the state takes no credit") {
  Timeline w(schematic());
  const Handle holding = w.state("holding", "X"), near = w.state("near", "T");
  const Handle drop = w.tryOf("drop", "X"), goto_t = w.tryOf("goto", "T");
  const Handle reward = w.reward();
  double t = 0;
  for (int i = 0; i < 6; ++i, t += 30) {
    // Holding X, then near T, then the drop: rewarded a frame after it ends.
    w.begin(holding, t);
    w.act(goto_t, t + 1, 2.0);
    w.begin(near, t + 2.9);
    w.act(drop, t + 3.2);
    w.store.end(holding, t + 3.3);
    w.instant(reward, t + 3.4);
    w.end(near, t + 8);
    // And a drop near T without holding X (it fails at once): nothing.
    w.begin(near, t + 12);
    w.act(drop, t + 13, 0.0);
    w.end(near, t + 16);
  }
  w.miner.advance(t + 60);
  INFO(w.implications());
  const MinedPattern* full = w.pattern({holding, near, drop}, reward);
  const MinedPattern* without = w.pattern({near, drop}, reward);
  REQUIRE(full);
  REQUIRE(without);
  CHECK(full->occurrences == 6);
  CHECK(full->tv.strength() == Approx(1.0));  // within the latency of a percept: at once
  CHECK(full->surviving);
  CHECK(without->occurrences == 12);
  CHECK(without->tv.strength() == Approx(0.5));
  // The goto before the drop does not take the drop's reward: the drop ended after it.
  const MinedPattern* go = w.pattern({holding, goto_t}, reward);
  REQUIRE(go);
  CHECK(go->tv.strength() == Approx(0.0));
  // Nor does the state that lasted until the reward: an action came after its onset.
  const MinedPattern* lasting = w.pattern({near}, reward);
  REQUIRE(lasting);
  CHECK(lasting->tv.strength() == Approx(0.0));
}

TEST_CASE("a condition the action was never seen without is kept") {
  Timeline w(schematic());
  const Handle holding = w.state("holding", "X"), near = w.state("near", "T");
  const Handle drop = w.tryOf("drop", "X");
  const Handle reward = w.reward();
  double t = 0;
  for (int i = 0; i < 6; ++i, t += 30) {
    // Every drop is made while holding X (one can only drop what one holds).
    w.store.begin(holding, t);
    w.begin(near, t + 1);
    w.act(drop, t + 2);
    w.store.end(holding, t + 2.1);
    w.instant(reward, t + 2.2);
    w.end(near, t + 5);
  }
  w.miner.advance(t + 60);
  const MinedPattern* full = w.pattern({holding, near, drop}, reward);
  const MinedPattern* without = w.pattern({near, drop}, reward);
  REQUIRE(full);
  REQUIRE(without);
  CHECK(without->tv.strength() == Approx(full->tv.strength()));
  // It predicts no better, but the rest never came without it: a precondition.
  CHECK_FALSE(full->redundant);
  CHECK(full->surviving);
}

// Six episodes of a teacher who says one word at the start of each: it holds
// throughout, and a drop near T is rewarded. The patterns with and without
// the word, mined with `o`.
struct OneWordTeacher {
  Timeline w;
  const MinedPattern* with = nullptr;
  const MinedPattern* without = nullptr;

  explicit OneWordTeacher(MinerOptions o) : w(std::move(o)) {
    const Handle told = w.state("Told", "fetch"), near = w.state("near", "T");
    const Handle drop = w.tryOf("drop", "X");
    const Handle reward = w.reward();
    double t = 0;
    for (int i = 0; i < 6; ++i, t += 30) {
      w.begin(told, t);
      w.begin(near, t + 1);
      w.act(drop, t + 2);
      w.instant(reward, t + 2.2);
      w.end(near, t + 5);
      w.end(told, t + 29.9);
    }
    w.miner.advance(t + 1);
    with = w.pattern({told, near, drop}, reward);
    without = w.pattern({near, drop}, reward);
  }
};

TEST_CASE("a state that holds nearly all the time is no precondition: it adds nothing") {
  MinerOptions o = schematic();
  o.antecedents = {"try", "holding", "near", "Told"};
  OneWordTeacher one(o);
  INFO(one.w.implications());
  REQUIRE(one.with);
  REQUIRE(one.without);
  CHECK(one.without->surviving);
  // The rest was never seen without the word, but the word always held:
  // the longer pattern says nothing more and is not written.
  CHECK(one.with->redundant);
  CHECK_FALSE(one.with->surviving);
  CHECK(one.with->shortfall == MinedPattern::Shortfall::kRedundant);
  CHECK(one.without->shortfall == MinedPattern::Shortfall::kNone);
  // With a share above 1, the word counts as a precondition again.
  o.max_precondition_share = 1.5;
  OneWordTeacher again(o);
  REQUIRE(again.with);
  CHECK_FALSE(again.with->redundant);
}

TEST_CASE("what an action leaves as it was is learned") {
  Timeline w(schematic());
  const Handle holding = w.state("holding", "X"), near = w.state("near", "T");
  const Handle goto_b = w.tryOf("goto", "B");
  double t = 0;
  for (int i = 0; i < 4; ++i, t += 20) {
    // Holding X and near T; a goto to B keeps the first and ends the second.
    w.store.begin(holding, t);
    w.begin(near, t);
    w.begin(goto_b, t + 1);
    w.end(near, t + 2);
    w.end(goto_b, t + 4);
    w.end(holding, t + 6);
  }
  auto lasts = [&](Handle state) {
    const Handle seq = w.space.findLink(AtomType::kSequentialAndLink, {state, goto_b});
    REQUIRE(seq);
    const Handle keeps = w.space.findLink(AtomType::kPredictiveImplicationLink, {seq, state});
    REQUIRE(keeps);
    return w.space.truthValue(keeps);
  };
  CHECK(lasts(holding).strength() == Approx(1.0));
  CHECK(lasts(holding).count() == Approx(4.0));
  CHECK(lasts(near).strength() == Approx(0.0));
}

TEST_CASE("with a half-life, a reward that stopped coming stops being promised") {
  MinerOptions o = schematic();
  o.evidence_half_life = 60;
  Timeline faded(o);
  o.evidence_half_life = 0;
  Timeline kept(o);
  for (Timeline* w : {&faded, &kept}) {
    const Handle holding = w->state("holding", "X"), lift = w->tryOf("lift", "X");
    const Handle reward = w->reward();
    for (int i = 0; i < 20; ++i) {
      const double t = 30.0 * i;
      // Rewarded for the first ten lifts, then not.
      w->act(lift, t);
      w->begin(holding, t + 0.1);
      if (i < 10) w->instant(reward, t + 0.2);
      w->end(holding, t + 2);
    }
    w->miner.advance(20 * 30.0 + 60);
  }
  auto strength = [](Timeline& w) {
    const MinedPattern* p = w.pattern({w.tryOf("lift", "X")}, w.reward());
    REQUIRE(p);
    return p->tv.strength();
  };
  CHECK(strength(kept) == Approx(0.5));
  CHECK(strength(faded) < 0.1);
}

TEST_CASE(
    "a planted Context & Action pattern is mined at its planted rate with rising confidence") {
  MinerOptions o = surprising();
  o.latency = 0;
  Timeline w(o);
  const Handle ctx = w.state("near", "T"), act = w.tryOf("drop", "X"), reward = w.reward();
  const Handle noise[] = {w.tryOf("bark", "Y"), w.tryOf("sit", "Y"), w.state("near", "Z")};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  const double planted = 0.7, dt = 0.1;
  double confidence_early = 0;
  double ctx_ends = -1;
  for (int f = 0; f < 40000; ++f) {
    const double t = f * dt;
    if (ctx_ends < 0 && unit(rng) < 0.004) {  // near T for a second, the drop within it
      w.store.begin(ctx, t);
      ctx_ends = t + 1.0;
    }
    const bool in_context = ctx_ends > 0 && t >= ctx_ends - 0.55 && t < ctx_ends - 0.45;
    if (in_context || unit(rng) < 0.004) {  // the drop also alone: the context matters
      w.store.instant(act, t);
      if (in_context && unit(rng) < planted) w.store.instant(reward, t);
    }
    if (ctx_ends > 0 && t >= ctx_ends - 1e-9) {
      w.store.end(ctx, t);
      ctx_ends = -1;
    }
    if (unit(rng) < 0.005) w.store.instant(noise[0], t);
    if (unit(rng) < 0.005) w.store.instant(noise[1], t);
    if (unit(rng) < 0.002) w.store.instant(noise[2], t);
    if (unit(rng) < 0.0005) w.store.instant(reward, t);  // and a reward sometimes out of nowhere
    w.miner.advance(t);
    if (f == 10000) {
      if (const auto* p = w.pattern({ctx, act}, reward)) confidence_early = p->tv.confidence();
    }
  }
  const MinedPattern* p = w.pattern({ctx, act}, reward);
  REQUIRE(p);
  INFO("strength " << p->tv.strength() << " count " << p->resolved << " lift " << p->lift);
  CHECK(p->surviving);
  CHECK(p->tv.strength() == Approx(planted).margin(0.07));
  CHECK(p->tv.confidence() > confidence_early);
  CHECK(confidence_early > 0);
  REQUIRE(p->implication);
  CHECK(pln::shorthand(w.space, p->implication) == "PredImp(SeqAnd(near T, try drop X), Reward)");
  CHECK(w.space.truthValue(p->implication) == p->tv);
  // The drop alone predicts the reward much less well, and noise not at all.
  const MinedPattern* alone = w.pattern({act}, reward);
  REQUIRE(alone);
  CHECK(alone->tv.strength() < p->tv.strength() - 0.2);
  for (const MinedPattern* m : w.miner.surviving()) {
    for (Handle e : m->elements) {
      for (Handle n : noise) CHECK(e != n);
    }
  }
}

TEST_CASE("a single reward makes an implication for a single-case target, not for another") {
  MinerOptions o = schematic();
  o.single_case_targets = {"Reward"};
  Timeline w(o);
  const Handle near = w.state("near", "X"), holding = w.state("holding", "X");
  const Handle lift = w.tryOf("lift", "X"), drop = w.tryOf("drop", "X");
  const Handle reward = w.reward();
  // Once: near X, a lift, holding X, then a drop rewarded a frame after it ends.
  w.begin(near, 1);
  w.act(lift, 2, 0.5);
  w.begin(holding, 2.6);
  w.act(drop, 4, 0.2);
  w.end(holding, 4.2);
  w.instant(reward, 4.3);
  for (double t = 5; t < 60; t += 1) w.miner.advance(t);
  const MinedPattern* rewarded = w.pattern({holding, drop}, reward);
  REQUIRE(rewarded);
  CHECK(rewarded->surviving);
  CHECK(rewarded->tv.strength() == Approx(1.0));
  // Holding after one lift needs min_count (3) cases as before.
  const MinedPattern* held = w.pattern({near, lift}, holding);
  REQUIRE(held);
  CHECK(held->resolved == 1);
  CHECK_FALSE(held->surviving);
  CHECK(held->shortfall == MinedPattern::Shortfall::kTooFewCases);
  INFO(w.implications());
  CHECK(w.implications().find("PredImp(SeqAnd(holding X, try drop X), Reward)") !=
        std::string::npos);

  // Without it, one case is not enough.
  Timeline plain(schematic());
  plain.begin(plain.state("holding", "X"), 2.6);
  plain.act(plain.tryOf("drop", "X"), 4, 0.2);
  plain.end(plain.state("holding", "X"), 4.2);
  plain.instant(plain.reward(), 4.3);
  for (double t = 5; t < 60; t += 1) plain.miner.advance(t);
  const MinedPattern* once =
      plain.pattern({plain.state("holding", "X"), plain.tryOf("drop", "X")}, plain.reward());
  REQUIRE(once);
  CHECK_FALSE(once->surviving);
}

TEST_CASE("a single-case target's pattern is followed however often it failed, others are not") {
  // Twelve unrewarded drops (4 x min_count: "clearly unpredictive"), then the
  // teacher begins to reward them, as after a reversal.
  auto run = [](std::vector<std::string> single) {
    MinerOptions o = schematic();
    o.single_case_targets = std::move(single);
    Timeline w(o);
    const Handle holding = w.state("holding", "X"), drop = w.tryOf("drop", "X");
    double t = 1;
    for (int i = 0; i < 15; ++i, t += 10) {
      w.begin(holding, t);
      w.act(drop, t + 1, 0.2);
      w.end(holding, t + 1.2);
      if (i >= 12) w.instant(w.reward(), t + 1.3);
      for (double u = t; u < t + 10; u += 1) w.miner.advance(u);
    }
    for (double u = t; u < t + 60; u += 1) w.miner.advance(u);
    const MinedPattern* p = w.pattern({holding, drop}, w.reward());
    REQUIRE(p);
    return *p;
  };
  const MinedPattern single = run({"Reward"});
  CHECK_FALSE(single.rejected);
  CHECK(single.resolved == 15);  // the three rewarded drops counted
  CHECK(single.tv.strength() == Approx(3.0 / 15.0));
  const MinedPattern plain = run({});
  CHECK(plain.rejected);
  CHECK(plain.resolved < 15);  // no longer followed: the later rewards are not seen
}

TEST_CASE("pure noise yields no implication above the surprisingness thresholds") {
  MinerOptions o = surprising();
  Timeline w(o);
  std::vector<Handle> atoms;
  for (const char* a : {"goto", "lift", "drop", "bark"}) atoms.push_back(w.tryOf(a, "X"));
  atoms.push_back(w.state("near", "T"));
  const Handle reward = w.reward();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int f = 0; f < 40000; ++f) {
    const double t = f * 0.1;
    for (Handle a : atoms) {
      if (unit(rng) < 0.01) w.store.instant(a, t);
    }
    if (unit(rng) < 0.01) w.store.instant(reward, t);
    w.miner.advance(t);
  }
  CHECK(w.miner.stats().candidates > 5);  // it did look
  for (const MinedPattern* m : w.miner.surviving()) {
    UNSCOPED_INFO(pln::shorthand(w.space, m->implication)
                  << " " << m->tv.toString() << " n=" << m->resolved << " lift=" << m->lift
                  << " base=" << w.miner.baseStrength(reward));
  }
  CHECK(w.miner.surviving().empty());
  CHECK(w.miner.stats().implications == 0);
  // Each falls short on its count or its gain: none gets as far as its context.
  std::size_t weighed = 0;
  for (const MinedPattern* m : w.miner.candidates(reward)) {
    using Shortfall = MinedPattern::Shortfall;
    if (m->shortfall != Shortfall::kTooFewCases && m->shortfall != Shortfall::kNoGain) ++weighed;
  }
  CHECK(weighed == 0);
}

TEST_CASE("an occurrence while the target already holds is not evidence about it") {
  MinerOptions o = schematic();
  o.targets = {"near"};
  o.latency = 0;
  o.k = 0.5;
  Timeline w(o);
  const Handle near = w.state("near", "Ball");
  const Handle go = w.tryOf("goto", "Ball");
  // Already near: five gotos that cannot bring nearness about.
  w.begin(near, 0);
  for (int i = 1; i <= 5; ++i) w.act(go, i, 0.1);
  w.end(near, 6);
  // Then four gotos from afar, each followed by coming near 0.5 s after it ended.
  for (int k = 0; k < 4; ++k) {
    const double start = 10 + 10 * k;
    w.act(go, start, 0.1);
    w.begin(near, start + 0.6);
    w.end(near, start + 5);
  }
  w.miner.advance(80);
  const MinedPattern* p = w.pattern({go}, near);
  REQUIRE(p);
  CHECK(p->occurrences == 4);
  CHECK(p->tv.strength() == Approx(0.5));  // w = k / (diff + k), k = 0.5, diff 0.5
}

TEST_CASE("the miner's data file loads, and its mistakes name the file and field") {
  const MinerOptions o = MinerOptions::load(FETCHWORLD_AGENT_DATA_DIR "/miner.json");
  CHECK(o.targets == std::vector<std::string>{"Reward", "Punishment", "holding", "near", "by"});
  CHECK(o.context_for.at("by") == std::vector<std::string>{"Reward", "Punishment"});
  CHECK(o.onset_for.at("walking") == std::vector<std::string>{"Punishment"});
  CHECK(o.actions == std::vector<std::string>{"try"});
  CHECK(o.max_length == 4);
  const std::string ok = R"("targets": ["R"], "actions": ["try"])";
  CHECK_THROWS_WITH(MinerOptions::parse(R"({"targets": [], "actions": ["try"]})", "m.json"),
                    "m.json: targets: expected at least one target predicate");
  CHECK_THROWS_WITH(
      MinerOptions::parse(R"({"targets": ["R"]})", "m.json"),
      Catch::StartsWith("m.json: actions: expected the predicate(s) of the agent's own actions"));
  CHECK_THROWS_WITH(MinerOptions::parse("{" + ok + R"(, "max_length": 9})", "m.json"),
                    "m.json: max_length: expected a whole number from 1 to 4");
  CHECK_THROWS_WITH(MinerOptions::parse("{" + ok + R"(, "k": -1})", "m.json"),
                    "m.json: k: expected a positive number");
  CHECK_THROWS_WITH(MinerOptions::parse("{" + ok + R"(, "latency": -1})", "m.json"),
                    "m.json: latency: expected a number of at least 0");
  CHECK_THROWS_WITH(
      MinerOptions::parse("{" + ok + R"(, "single_case_targets": ["holding"]})", "m.json"),
      "m.json: single_case_targets: 'holding' is not one of the targets");
}

TEST_CASE("an action target is proposed only by actions, not by another state's onset") {
  auto mine = [](std::vector<std::string> action_targets) {
    MinerOptions o = schematic();
    o.targets = {"holding", "near"};
    o.action_targets = std::move(action_targets);
    auto w = std::make_unique<Timeline>(o);
    const Handle held = w->state("holding", "X"), near = w->state("near", "Y");
    const Handle go = w->tryOf("goto", "Y");
    // Each time: X comes into hand, then a goto to Y brings Y near.
    for (double t = 10; t < 100; t += 10) {
      w->begin(held, t);
      w->act(go, t + 0.5, 0.5);
      w->begin(near, t + 1.05);
      w->end(near, t + 5);
      w->end(held, t + 5);
    }
    const bool by_onset = w->pattern({held}, near) != nullptr;
    const bool by_action = w->pattern({held, go}, near) != nullptr || w->pattern({go}, near);
    return std::pair(by_onset, by_action);
  };
  CHECK(mine({}) == std::pair(true, true));
  CHECK(mine({"near"}) == std::pair(false, true));
  CHECK_THROWS_WITH(
      MinerOptions::parse(
          R"({"targets": ["Reward"], "actions": ["try"], "action_targets": ["holding"]})",
          "m.json"),
      "m.json: action_targets: 'holding' is not one of the targets");
}

TEST_CASE("a context_for antecedent is only an action's context, for its targets, one at a time") {
  // Where things lie (two relations) as the agent acts; a reward and
  // something in hand follow each time.
  auto mine = [](bool restricted) {
    MinerOptions o = schematic();
    o.targets = {"Reward", "holding"};
    o.antecedents.push_back("by");
    o.single_case_targets = {"Reward"};
    if (restricted) o.context_for["by"] = {"Reward"};
    auto w = std::make_unique<Timeline>(o);
    const Handle by1 = w->state("by", "A"), by2 = w->state("by", "B");
    const Handle held = w->state("holding", "X"), go = w->tryOf("goto", "Y");
    for (double t = 10; t < 100; t += 10) {
      w->begin(by1, t);
      w->begin(by2, t + 0.1);
      w->act(go, t + 0.5, 0.5);
      w->instant(w->reward(), t + 1.05);
      w->begin(held, t + 1.05);
      w->end(held, t + 5);
      w->end(by1, t + 6);
      w->end(by2, t + 6);
    }
    std::vector<bool> found;
    for (const auto& [elements, target] :
         std::vector<std::pair<std::vector<Handle>, Handle>>{{{by1, go}, w->reward()},
                                                             {{by1}, w->reward()},
                                                             {{by1, by2, go}, w->reward()},
                                                             {{by1, go}, held}}) {
      found.push_back(w->pattern(elements, target) != nullptr);
    }
    return found;
  };
  // By default a relation is an onset, a context of any target, and combined with another.
  CHECK(mine(false) == std::vector<bool>{true, true, true, true});
  // context_for: the context of a reward's action, alone.
  CHECK(mine(true) == std::vector<bool>{true, false, false, false});
  const std::string ok =
      R"("targets": ["R", "holding"], "actions": ["try"], "antecedents": ["by", "try"])";
  CHECK_THROWS_WITH(
      MinerOptions::parse("{" + ok + R"(, "context_for": {"near": ["R"]}})", "m.json"),
      "m.json: context_for: 'near' is not one of the antecedents");
  CHECK_THROWS_WITH(MinerOptions::parse("{" + ok + R"(, "context_for": {"by": ["S"]}})", "m.json"),
                    "m.json: context_for: 'S' is not one of the targets");
  CHECK_THROWS_WITH(MinerOptions::parse("{" + ok + R"(, "context_for": ["by"]})", "m.json"),
                    "m.json: context_for: expected an object of antecedent: [targets]");
}

TEST_CASE("an onset_for antecedent predicts by its onset, in its context, only its targets") {
  // After "stay" the body starting to move is punished at once; after
  // "fetch" it is not, and a bark on the way is rewarded.
  auto mine = [](bool onset_for) {
    MinerOptions o = schematic();
    o.targets = {"Reward", "Punishment", "holding"};
    o.antecedents = {"try", "Told", "walking"};
    o.single_case_targets = {"Reward", "Punishment"};
    if (onset_for) o.onset_for["walking"] = {"Punishment"};
    auto w = std::make_unique<Timeline>(o);
    const Handle stay = w->state("Told", "stay"), fetch = w->state("Told", "fetch");
    const Handle walking = w->state("walking", "me"), go = w->tryOf("goto", "Y");
    const Handle bark = w->tryOf("bark", "Y");
    const Handle punishment = w->space.addLink(
        AtomType::kEvaluationLink, {w->space.addNode(AtomType::kPredicateNode, "Punishment")});
    for (double t = 10; t < 200; t += 20) {
      w->begin(stay, t);
      w->act(go, t + 0.5, 1.0);
      w->begin(walking, t + 0.6);
      w->instant(punishment, t + 0.65);
      w->end(walking, t + 1.5);
      w->end(stay, t + 2);
      w->begin(fetch, t + 10);
      w->act(go, t + 10.5, 1.0);
      w->begin(walking, t + 10.6);
      w->act(bark, t + 11.0, 0.1);
      w->instant(w->reward(), t + 11.15);
      w->end(walking, t + 11.5);
      w->end(fetch, t + 12);
    }
    return std::vector<bool>{w->pattern({stay, walking}, punishment) != nullptr,
                             w->pattern({walking}, punishment) != nullptr,
                             w->pattern({walking}, w->reward()) != nullptr,
                             w->pattern({walking, bark}, w->reward()) != nullptr};
  };
  // By default an onset stands alone and is the context of an action.
  CHECK(mine(false) == std::vector<bool>{false, true, true, true});
  // onset_for: its onset in the context of what held (the word), for its targets only.
  CHECK(mine(true) == std::vector<bool>{true, true, false, false});
  const std::string ok =
      R"("targets": ["R"], "actions": ["try"], "antecedents": ["by", "walking", "try"])";
  CHECK_THROWS_WITH(
      MinerOptions::parse("{" + ok + R"(, "onset_for": {"walking": ["S"]}})", "m.json"),
      "m.json: onset_for: 'S' is not one of the targets");
  CHECK_THROWS_WITH(
      MinerOptions::parse(
          "{" + ok + R"(, "context_for": {"by": ["R"]}, "onset_for": {"by": ["R"]}})", "m.json"),
      "m.json: onset_for: 'by' is in context_for too: it is one or the other");
}
