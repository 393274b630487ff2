#pragma once
// The temporal semantics of section 5 of the paper: events are intervals, and
// a PredictiveImplication A B weighs how soon an event of B initiates after an
// event of A terminates.

#include <vector>

#include "agent/atoms/TruthValue.h"

namespace fetchworld::agent::pln {

struct Interval {
  double start = 0;
  double end = 0;  // equal to start for an instantaneous event
};

// w(x, y): 0 when y terminated before x initiated; 1 when y initiates as x
// terminates (or overlaps it); k / (diff + k) for diff = start(y) - end(x) > 0.
double timeWeight(const Interval& x, const Interval& y, double k);

// Direct evaluation of PredictiveImplication A B from event lists: for each
// event x of A the weight of the best event y of B, averaged over A's events;
// the count is the number of A's events, so failures count as evidence.
TruthValue predictiveImplication(const std::vector<Interval>& a, const std::vector<Interval>& b,
                                 double k, double K = kDefaultK);

}  // namespace fetchworld::agent::pln
