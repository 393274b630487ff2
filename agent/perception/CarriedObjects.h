#pragma once
// What others do, as the agent sees it: another body carrying a thing. A
// thing is carried by another when it is off the floor within reach of that
// body, lower than its top (not lying on it), and moves with it. Picking up
// and putting down are the carrying's start and end; where the thing was put
// is then a relation like any other (ObjectRelations). No kind is known
// here: anything larger can carry, a teacher as another agent.

#include <string>
#include <utility>
#include <vector>

#include "agent/perception/ObjectRecognizer.h"

namespace fetchworld::agent {

struct CarryingOptions {
  double reach = 0.6;          // m beyond the carrier's footprint
  double off_floor = 0.15;     // m between the thing's bottom and the floor
  double same_velocity = 0.5;  // m/s: moving with the carrier
};

// The (carrier, carried) pairs of the visible objects, the agent's own
// carried thing excepted; names.
std::vector<std::pair<std::string, std::string>> carriedObjects(const ObjectRecognizer& objects,
                                                                const CarryingOptions& options);

}  // namespace fetchworld::agent
