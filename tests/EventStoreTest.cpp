// Tests agent/events/EventStore: intervals, windows, summaries and forgetting.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "agent/events/EventStore.h"

using namespace fetchworld::agent;

namespace {
Handle event(AtomSpace& s, const std::string& predicate, const std::string& argument = "") {
  std::vector<Handle> out = {s.addNode(AtomType::kPredicateNode, predicate)};
  if (!argument.empty()) out.push_back(s.addNode(AtomType::kConceptNode, argument));
  return s.addLink(AtomType::kEvaluationLink, out);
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
