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

TEST_CASE(
    "an atom's events in a window are found from its newest back, and all of them where they "
    "overlap") {
  AtomSpace s;
  EventStore store;
  const Handle near = event(s, "near", "x"), bark = event(s, "bark");
  for (int i = 0; i < 10; ++i) {
    store.begin(near, i * 10.0);
    store.end(near, i * 10.0 + 4);
  }
  store.begin(near, 100);  // open
  const auto starts = [](const std::vector<const Event*>& events) {
    std::vector<double> out;
    for (const Event* e : events) out.push_back(e->start);
    return out;
  };
  CHECK(starts(store.of(near, 33, 52)) == std::vector<double>{30, 40, 50});
  CHECK(starts(store.of(near, 35, 52)) == std::vector<double>{40, 50});
  CHECK(starts(store.of(near, 34, 39)) == std::vector<double>{30});  // it ended at 34
  CHECK(starts(store.of(near, 35, 39)).empty());
  CHECK(starts(store.of(near, 0, 0)) == std::vector<double>{0});
  CHECK(starts(store.of(near, 200, 300)) == std::vector<double>{100});  // open: it lasts
  CHECK(starts(store.of(near, 95, 99)).empty());
  // An instant of an atom while it is open: the events overlap, and each is still found.
  store.begin(bark, 1);
  store.instant(bark, 2);
  store.instant(bark, 3);
  store.end(bark, 20);
  CHECK(starts(store.of(bark, 10, 12)) == std::vector<double>{1});
  CHECK(starts(store.of(bark, 2, 2.5)) == std::vector<double>{1, 2});
}
