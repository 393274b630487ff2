// Tests the miner's Context & Action => Goal form (MinerOptions::actions) on
// scripted timelines: what held as an action began, the action, and what
// followed; a later action taking the credit; preconditions; what an action
// leaves as it was; fading evidence.
#include <catch2/catch.hpp>

#include "agent/events/EventStore.h"
#include "agent/mining/TemporalMiner.h"
#include "agent/pln/TrajectoryPrinter.h"

using namespace fetchworld::agent;

namespace {

struct Timeline {
  AtomSpace space;
  EventStore store;
  TemporalMiner miner;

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
  return o;
}

}  // namespace

TEST_CASE(
    "schematic form: a drop near T is rewarded only while holding X; the state takes no credit") {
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

TEST_CASE("schematic form: a condition the action was never seen without is kept") {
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

TEST_CASE("schematic form: what an action leaves as it was is learned") {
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

TEST_CASE("schematic form: with a half-life, a reward that stopped coming stops being promised") {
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
