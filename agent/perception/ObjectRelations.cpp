#include "agent/perception/ObjectRelations.h"

#include <algorithm>

namespace fetchworld::agent {

double ObjectRelations::gap(const PerceivedObject& a, const PerceivedObject& b) {
  const double centres = (a.position - b.position).head<2>().norm();
  return std::max(0.0, centres - a.radius - b.radius);
}

std::vector<ObjectRelations::Pair> ObjectRelations::update(const ObjectRecognizer& objects,
                                                           double now,
                                                           const std::vector<Pair>& before) {
  const PerceivedObject* held = objects.held();
  if (held) active_[held->name] = now;
  std::erase_if(active_, [&](const auto& a) {
    return now - a.second > options_.attention_seconds || !objects.find(a.first);
  });
  std::vector<Pair> out;
  auto consider = [&](const PerceivedObject& a, const PerceivedObject& b) {
    // What is in hand is carried, not lying by anything.
    if (&a == &b || &a == held || &b == held || gap(a, b) > options_.distance) return;
    const bool a_first = a.radius < b.radius || (a.radius == b.radius && a.name < b.name);
    Pair p = a_first ? Pair(a.name, b.name) : Pair(b.name, a.name);
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(std::move(p));
  };
  for (const auto& [name, since] : active_) {
    const PerceivedObject* a = objects.find(name);
    for (const auto& b : objects.objects()) consider(*a, b);
  }
  for (const auto& [first, second] : before) {
    const PerceivedObject* a = objects.find(first);
    const PerceivedObject* b = objects.find(second);
    if (a && b) consider(*a, *b);
  }
  return out;
}

}  // namespace fetchworld::agent
