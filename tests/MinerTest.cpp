// Tests agent/events/EventStore and agent/mining/TemporalMiner on synthetic
// event streams with planted patterns, on pure noise, and on a simulated
// stream of the paper's stage-1 schedule.
#include <catch2/catch.hpp>

#include <iostream>
#include <random>

#include "agent/events/EventStore.h"
#include "agent/mining/TemporalMiner.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld::agent;

namespace {

Handle event(AtomSpace& s, const std::string& predicate, const std::string& argument = "") {
  std::vector<Handle> out = {s.addNode(AtomType::kPredicateNode, predicate)};
  if (!argument.empty()) out.push_back(s.addNode(AtomType::kConceptNode, argument));
  return s.addLink(AtomType::kEvaluationLink, out);
}

Handle done(AtomSpace& s, const std::string& action, const std::string& object) {
  return s.addLink(
      AtomType::kEvaluationLink,
      {s.addNode(AtomType::kPredicateNode, "done"),
       s.addLink(AtomType::kExecutionLink, {s.addNode(AtomType::kGroundedSchemaNode, action),
                                            s.addNode(AtomType::kConceptNode, object)})});
}

MinerOptions options(std::vector<std::string> targets) {
  MinerOptions o;
  o.targets = std::move(targets);
  o.k = 0.5;
  o.lookback = 5.0;
  o.max_gap = 1.0;
  return o;
}

}  // namespace

TEST_CASE("the event store keeps intervals, answers windows and forgets by its policy") {
  AtomSpace s;
  EventStoreOptions o;
  o.horizon = 10;
  o.max_events = 100;
  EventStore store(o);
  const Handle a = event(s, "holding", "x"), b = event(s, "Reward");
  std::vector<std::string> log;
  store.subscribe([&](const Event& e, EventStore::Change c) {
    log.push_back((c == EventStore::Change::kStarted ? "+" : "-") + std::to_string(e.seq));
  });
  store.begin(a, 1.0);
  store.begin(a, 1.5);  // already open: nothing
  store.instant(b, 2.0);
  store.end(a, 3.0);
  CHECK(log == std::vector<std::string>{"+0", "+1", "-1", "-0"});
  REQUIRE(store.between(2.5, 2.6).size() == 1);
  CHECK(store.between(2.5, 2.6)[0]->atom == a);
  CHECK(store.between(0, 5).size() == 2);
  CHECK(store.of(a, 0, 5).front()->end == 3.0);
  CHECK(store.summary(a).duration == Approx(2.0));
  store.forget(12.5);  // a ended at 3: 9.5 s ago, kept
  CHECK(store.events().size() == 2);
  store.forget(13.5);
  CHECK(store.events().size() == 0);
  CHECK(store.summary(a).count == 1);  // the summary outlives the events
  for (int i = 0; i < 150; ++i) store.instant(b, 20 + i * 0.01);
  store.forget(21.0);
  CHECK(store.events().size() == 100);
}

TEST_CASE("a planted SequentialAnd is mined at its planted rate with rising confidence") {
  AtomSpace s;
  EventStore store;
  TemporalMiner miner(s, store, options({"T"}));
  const Handle A = event(s, "A"), B = event(s, "B"), T = event(s, "T");
  const Handle noise[] = {event(s, "C"), event(s, "D"), event(s, "E")};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(0, 1);
  const double planted = 0.7, dt = 0.1;
  double confidence_early = 0;
  double pending_b = -1, pending_t = -1;
  for (int f = 0; f < 40000; ++f) {
    const double t = f * dt;
    if (unit(rng) < 0.004) {  // A, then B 0.5 s later, then T at once with the planted rate
      store.instant(A, t);
      pending_b = t + 0.5;
    }
    if (pending_b > 0 && t >= pending_b - 1e-9) {
      store.instant(B, t);
      if (unit(rng) < planted) pending_t = t;
      pending_b = -1;
    }
    if (unit(rng) < 0.004) store.instant(B, t);  // B also alone: the conjunction matters
    for (Handle n : noise) {
      if (unit(rng) < 0.005) store.instant(n, t);
    }
    if (unit(rng) < 0.0005) store.instant(T, t);  // and T sometimes out of nowhere
    if (pending_t >= 0) {
      store.instant(T, t);
      pending_t = -1;
    }
    miner.advance(t);
    if (f == 10000) {
      if (const auto* p = miner.find({A, B}, T)) confidence_early = p->tv.confidence();
    }
  }
  const MinedPattern* p = miner.find({A, B}, T);
  REQUIRE(p);
  INFO("strength " << p->tv.strength() << " count " << p->resolved << " lift " << p->lift);
  CHECK(p->surviving);
  CHECK(p->tv.strength() == Approx(planted).margin(0.05));
  CHECK(p->tv.confidence() > confidence_early);
  CHECK(confidence_early > 0);
  REQUIRE(p->implication);
  CHECK(pln::shorthand(s, p->implication) == "PredImp(SeqAnd(A, B), T)");
  CHECK(s.truthValue(p->implication) == p->tv);
  // B alone predicts T about half as well, and noise not at all.
  const MinedPattern* b = miner.find({B}, T);
  REQUIRE(b);
  CHECK(b->tv.strength() < p->tv.strength() - 0.2);
  for (const MinedPattern* m : miner.surviving()) {
    for (Handle e : m->elements) {
      CHECK(e != noise[0]);
      CHECK(e != noise[1]);
      CHECK(e != noise[2]);
    }
  }
}

TEST_CASE("pure noise yields no implication above the surprisingness thresholds") {
  AtomSpace s;
  EventStore store;
  TemporalMiner miner(s, store, options({"T"}));
  std::vector<Handle> atoms;
  for (const char* n : {"A", "B", "C", "D", "E"}) atoms.push_back(event(s, n));
  const Handle T = event(s, "T");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int f = 0; f < 40000; ++f) {
    const double t = f * 0.1;
    for (Handle a : atoms) {
      if (unit(rng) < 0.01) store.instant(a, t);
    }
    if (unit(rng) < 0.01) store.instant(T, t);
    miner.advance(t);
  }
  CHECK(miner.stats().candidates > 50);  // it did look
  for (const MinedPattern* m : miner.surviving()) {
    UNSCOPED_INFO(pln::shorthand(s, m->implication)
                  << " " << m->tv.toString() << " n=" << m->resolved << " occ=" << m->occurrences
                  << " lift=" << m->lift << " base=" << miner.baseStrength(T));
  }
  CHECK(miner.surviving().empty());
  CHECK(miner.stats().implications == 0);
  for (Handle h : s.ofType(AtomType::kPredictiveImplicationLink)) {
    CHECK(s.truthValue(h).strength() < miner.baseStrength(T) + 0.2);
  }
}

TEST_CASE("on the paper's stage-1 schedule the miner finds what section 6.2 reports") {
  // An exploring agent: random gotos, lifts, barks and sits towards a ball
  // and a block. A lift succeeds right after a goto to the same object; the
  // teacher rewards holding the ball; a drop or the episode's end releases it.
  AtomSpace s;
  EventStore store;
  MinerOptions o = options({"Reward", "holding"});
  o.antecedents = {"done", "holding"};
  o.lookback = 10.0;
  o.max_gap = 2.0;
  TemporalMiner miner(s, store, o);
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> pick(0, 5);
  const std::string objects[] = {"Ball", "Block"};
  const Handle reward = event(s, "Reward");
  double t = 0;
  for (int episode = 0; episode < 80; ++episode) {
    std::string at;        // the object the agent stands at
    std::string carrying;  // what it holds
    for (int a = 0; a < 10; ++a) {
      const int choice = pick(rng);
      const std::string& object = objects[rng() % 2];
      t += 1.0;
      if (choice <= 1) {  // goto
        store.instant(done(s, "goto", object), t);
        at = object;
      } else if (choice == 2 && carrying.empty() && !at.empty()) {  // lift
        store.instant(done(s, "lift", at), t);
        carrying = at;
        store.begin(event(s, "holding", at), t);
        if (at == "Ball") store.instant(reward, t + 0.1);
      } else if (choice == 3 && !carrying.empty()) {  // drop
        store.instant(done(s, "drop", carrying), t);
        store.end(event(s, "holding", carrying), t);
        carrying.clear();
      } else {
        store.instant(done(s, choice == 4 ? "bark" : "sit", object), t);
      }
      miner.advance(t);
      miner.advance(t + 0.1);
    }
    if (!carrying.empty()) store.end(event(s, "holding", carrying), t + 0.5);
    t += 5.0;
    miner.advance(t);
  }
  const Handle holding_ball = event(s, "holding", "Ball");
  // A done lift always leaves the ball in hand here: it alone predicts
  // holding, and the goto before it adds nothing.
  const MinedPattern* lift = miner.find({done(s, "lift", "Ball")}, holding_ball);
  REQUIRE(lift);
  INFO("lift -> holding: " << lift->tv.toString());
  CHECK(lift->surviving);
  CHECK(lift->tv.strength() > 0.8);
  const MinedPattern* fetch =
      miner.find({done(s, "goto", "Ball"), done(s, "lift", "Ball")}, holding_ball);
  REQUIRE(fetch);
  INFO("goto+lift -> holding: " << fetch->tv.toString() << " lift " << fetch->lift);
  CHECK(fetch->redundant);
  CHECK_FALSE(fetch->surviving);
  const MinedPattern* rewarded = miner.find({holding_ball}, reward);
  REQUIRE(rewarded);
  INFO("holding -> Reward: " << rewarded->tv.toString());
  CHECK(rewarded->surviving);
  CHECK(rewarded->tv.strength() > 0.8);
  CHECK(pln::shorthand(s, rewarded->implication) == "PredImp(holding Ball, Reward)");
  // Holding the block is never rewarded.
  const MinedPattern* block = miner.find({event(s, "holding", "Block")}, reward);
  CHECK((!block || !block->surviving));
}

TEST_CASE("an occurrence while the target already holds is not evidence about it") {
  AtomSpace s;
  EventStore store;
  TemporalMiner miner(s, store, options({"near"}));
  const Handle near = event(s, "near", "Ball");
  const Handle go = done(s, "goto", "Ball");
  double t = 0;
  auto at = [&](double time) {
    t = time;
    miner.advance(t);
  };
  // Already near: five gotos that cannot bring nearness about.
  store.begin(near, 0);
  for (int i = 1; i <= 5; ++i) {
    store.instant(go, i);
    at(i);
  }
  store.end(near, 6);
  at(6);
  // Then four gotos from afar, each followed by coming near.
  for (int k = 0; k < 4; ++k) {
    const double start = 10 + 10 * k;
    store.instant(go, start);
    at(start);
    store.begin(near, start + 0.5);
    at(start + 0.5);
    store.end(near, start + 5);
    at(start + 5);
  }
  at(t + 20);
  const MinedPattern* p = miner.find({go}, near);
  REQUIRE(p);
  CHECK(p->occurrences == 4);
  CHECK(p->tv.strength() == Approx(0.5));  // each came 0.5 s later: w = k / (diff + k), k = 0.5
}

TEST_CASE("the miner's data file loads, and its mistakes name the file and field") {
  const MinerOptions o = MinerOptions::load(FETCHWORLD_AGENT_DATA_DIR "/miner.json");
  CHECK(o.targets == std::vector<std::string>{"Reward", "holding", "near"});
  CHECK(o.max_length == 4);
  CHECK_THROWS_WITH(MinerOptions::parse(R"({"targets": []})", "m.json"),
                    "m.json: targets: expected at least one target predicate");
  CHECK_THROWS_WITH(MinerOptions::parse(R"({"targets": ["R"], "max_length": 9})", "m.json"),
                    "m.json: max_length: expected at most 4");
  CHECK_THROWS_WITH(MinerOptions::parse(R"({"targets": ["R"], "k": -1})", "m.json"),
                    "m.json: k: expected a positive number");
  CHECK_THROWS_WITH(MinerOptions::parse(R"({"targets": ["R"], "latency": -1})", "m.json"),
                    "m.json: latency: expected a number of at least 0");
  CHECK(o.actions == std::vector<std::string>{"try"});
}
