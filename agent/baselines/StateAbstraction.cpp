#include "agent/baselines/StateAbstraction.h"

#include <algorithm>
#include <vector>

#include "common/WireGeometry.h"

namespace fetchworld::agent {

StateAbstraction::StateAbstraction(const PredicateSet& predicates, double word_memory)
    : word_memory_(word_memory) {
  if (const auto* near = predicates.bySource(PredicateSource::kNearSelf)) {
    near_distance_ = near->threshold;
  }
}

void StateAbstraction::hear(const wire::Percept& p) {
  for (const auto& h : p.heard()) {
    word_ = h.text();
    word_time_ = p.time();
  }
  if (!word_.empty() && p.time() - word_time_ > word_memory_) word_.clear();
}

std::string StateAbstraction::observe(const wire::Percept& p, const ObjectRecognizer& objects) {
  const Eigen::Vector3d me = toEigen(p.self().position());
  const PerceivedObject* held = objects.held();
  const Eigen::Vector3d hand = held && p.self().has_hand() ? toEigen(p.self().hand()) : me;
  std::vector<std::string> near;
  for (const auto* o : objects.visible()) {
    if (o == held) continue;
    const double distance =
        std::min((o->position - me).head<2>().norm(), (o->position - hand).head<2>().norm());
    if (distance <= near_distance_) near.push_back(o->name);
  }
  std::sort(near.begin(), near.end());
  std::string state = "holding ";
  state += held ? held->name : "nothing";
  state += "; near";
  if (near.empty()) state += " nothing";
  for (const auto& n : near) state += " " + n;
  if (!word_.empty()) state += "; heard " + word_;
  return state;
}

}  // namespace fetchworld::agent
