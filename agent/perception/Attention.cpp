#include "agent/perception/Attention.h"

#include <algorithm>

#include "common/WireGeometry.h"

namespace fetchworld::agent {
namespace {

constexpr double kMovingSpeed = 0.3;     // m/s: an object seen faster than this moves
constexpr double kSourceDistance = 1.5;  // m: the farthest a sound's source is from where it came
constexpr std::size_t kRemembered = 8;   // salient objects kept

}  // namespace

void Attention::update(const wire::Percept& p, const ObjectRecognizer& objects) {
  const double now = p.time();
  for (const auto* o : objects.visible()) {
    if (o->velocity.norm() > kMovingSpeed && o != objects.held()) noticed(o->name, now);
  }
  for (const auto& h : p.heard()) {
    const Eigen::Vector3d from = toEigen(h.speaker_position());
    const PerceivedObject* source = nullptr;
    double best = kSourceDistance;
    for (const auto& o : objects.objects()) {
      const double d = (o.position - from).head<2>().norm();
      if (d < best) {
        best = d;
        source = &o;
      }
    }
    if (source) noticed(source->name, now);
  }
}

void Attention::noticed(const std::string& name, double now) {
  std::erase_if(salient_, [&](const auto& s) { return s.first == name; });
  salient_.emplace_back(name, now);
  if (salient_.size() > kRemembered) salient_.erase(salient_.begin());
}

}  // namespace fetchworld::agent
