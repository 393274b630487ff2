#pragma once
// Relations between perceived things, not only the agent's own: "X lies by
// Y" for two objects whose footprints on the floor are within a distance.
// There are as many pairs as objects squared, so only pairs with an object
// the agent held lately are looked at, and those already by each other are
// followed until they are not: a ball dropped by a crate stays by it, a
// crate by the wall it always stood at says nothing.

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agent/perception/ObjectRecognizer.h"

namespace fetchworld::agent {

struct RelationOptions {
  double distance = 0;            // m between footprints: stated by each predicate
  double attention_seconds = 10;  // how long after being held an object is looked at
};

class ObjectRelations {
 public:
  explicit ObjectRelations(RelationOptions options) : options_(options) {}

  // Names of objects, the smaller first (the one that lies by the other).
  using Pair = std::pair<std::string, std::string>;
  // The pairs by each other after `objects` took in the frame at `now`;
  // `before` are the pairs that were.
  std::vector<Pair> update(const ObjectRecognizer& objects, double now,
                           const std::vector<Pair>& before);
  // A new episode: the world was set anew, and what the agent handled before
  // says nothing of where things lie now (a ball put back by the block).
  void forget() { active_.clear(); }
  // The gap between two objects' footprints on the floor (m, 0 when they overlap).
  static double gap(const PerceivedObject& a, const PerceivedObject& b);

 private:
  RelationOptions options_;
  std::unordered_map<std::string, double> active_;  // object name -> when last held
};

}  // namespace fetchworld::agent
