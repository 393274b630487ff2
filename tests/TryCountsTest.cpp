// Tests TryCounts: what exploration knows of what it tried where.
#include <catch2/catch.hpp>

#include <cmath>

#include "agent/control/TryCounts.h"

using namespace fetchworld::agent;

TEST_CASE("tries are counted per context, whatever the order of its states") {
  TryCounts counts;
  const Handle holding(1), near_crate(2), near_teacher(3), goto_crate(10), drop(11);
  counts.tried({holding, near_teacher}, drop);
  counts.tried({near_teacher, holding}, drop);
  CHECK(counts.count({holding, near_teacher}, drop) == 2.0);
  CHECK(counts.novelty({near_teacher, holding}, drop, 1.0) == Approx(1.0 / 3.0));
  CHECK(counts.novelty({near_teacher, holding}, drop, 0.5) == Approx(1.0 / std::sqrt(3.0)));
  CHECK(counts.novelty({near_teacher, holding}, drop, 0.0) == 1.0);
  // The same action elsewhere, or another action here, is new.
  CHECK(counts.count({holding, near_crate}, drop) == 0.0);
  CHECK(counts.novelty({holding, near_crate}, drop, 1.0) == 1.0);
  CHECK(counts.count({holding, near_teacher}, goto_crate) == 0.0);
  // A context is its whole set of states: a part of it is another context.
  CHECK(counts.count({holding}, drop) == 0.0);
  CHECK(counts.count({}, drop) == 0.0);
}
