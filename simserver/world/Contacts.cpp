#include <algorithm>
#include <cmath>

#include "simserver/world/WorldImpl.h"

namespace fetchworld::sim {
namespace {
constexpr std::size_t kMaxTouchPerPercept = 16;
}  // namespace

void World::Impl::nearCallback(void* data, dGeomID g1, dGeomID g2) {
  static_cast<Impl*>(data)->collide(g1, g2);
}

void World::Impl::collide(dGeomID g1, dGeomID g2) {
  dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
  // The space also pairs static geoms with each other (the walls meet at the corners).
  if (!b1 && !b2) return;
  // Resting bodies are not integrated; contacts among them would be thrown away.
  if ((!b1 || !dBodyIsEnabled(b1)) && (!b2 || !dBodyIsEnabled(b2))) return;
  if (b1 && b2 && dAreConnected(b1, b2)) return;
  dContact contact[kMaxContactsLimit];
  const int n = dCollide(g1, g2, spec.physics.max_contacts, &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  const GeomKind k1 = tagKind(g1), k2 = tagKind(g2);
  const bool avatar_involved = k1 == GeomKind::kAvatar || k2 == GeomKind::kAvatar;
  const bool static_involved = k1 == GeomKind::kStatic || k2 == GeomKind::kStatic;
  double mu = spec.room.friction, bounce = spec.room.restitution;
  bool rolling = false;
  auto surface = [&](dGeomID g, GeomKind k, bool first) {
    if (k == GeomKind::kObject) {
      const ObjectSpec& o = *objects[tagIndex(g)].spec;
      mu = first ? o.friction : std::sqrt(mu * o.friction);
      bounce = first ? o.restitution : std::max(bounce, o.restitution);
      rolling = rolling || o.shape != Shape::kBox;
    } else if (k == GeomKind::kAvatar) {
      bounce = first ? 0.0 : bounce;
      mu = first ? spec.physics.avatar_friction : mu;
    }
  };
  if (k1 != GeomKind::kStatic) {
    surface(g1, k1, true);
    if (k2 != GeomKind::kStatic) surface(g2, k2, false);
  } else {
    surface(g2, k2, false);
  }
  // Avatars are driven by velocity: friction against the room would only fight the motor.
  if (avatar_involved && static_involved) mu = 0.0;
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = dContactBounce | dContactApprox1;
    s.mu = mu;
    s.bounce = bounce;
    s.bounce_vel = spec.physics.bounce_velocity;
    if (rolling && spec.physics.rolling_friction > 0) {
      s.mode |= dContactRolling;
      s.rho = spec.physics.rolling_friction;
      s.rho2 = 0;
      s.rhoN = 0;
    }
    dJointID j = dJointCreateContact(world, contacts, &contact[i]);
    dJointAttach(j, b1, b2);
  }
  // Touch: an avatar feels what it bumps into, but not the floor it stands on.
  auto touch = [&](dGeomID self, dGeomID other, double sign) {
    if (tagKind(self) != GeomKind::kAvatar || other == statics[0]) return;
    auto& list = avatars[tagIndex(self)].inbox.touch;
    if (list.size() >= kMaxTouchPerPercept) return;
    list.push_back({toEigen(contact[0].geom.pos), sign * toEigen(contact[0].geom.normal)});
  };
  touch(g1, g2, 1.0);
  touch(g2, g1, -1.0);
}

}  // namespace fetchworld::sim
