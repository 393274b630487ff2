#include "simserver/world/WorldImpl.h"

namespace fetchworld::sim {

bool World::Impl::overlapsAt(dGeomID g, const Eigen::Vector3d& p) {
  const dReal* old = dGeomGetPosition(g);
  const Eigen::Vector3d saved = toEigen(old);
  dGeomSetPosition(g, p.x(), p.y(), p.z());
  dGeomEnable(g);
  struct Probe {
    dGeomID self;
    bool hit = false;
  } probe{g};
  dSpaceCollide2(g, reinterpret_cast<dGeomID>(space), &probe, [](void* data, dGeomID a, dGeomID b) {
    auto* pr = static_cast<Probe*>(data);
    if (pr->hit) return;
    dGeomID other = a == pr->self ? b : a;
    if (other == pr->self) return;
    dContactGeom c[1];
    if (dCollide(pr->self, other, 1, c, sizeof(dContactGeom)) > 0 && c[0].depth > 1e-4) {
      pr->hit = true;
    }
  });
  dGeomSetPosition(g, saved.x(), saved.y(), saved.z());
  return probe.hit;
}

bool World::Impl::occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to, dGeomID target,
                           dGeomID viewer) const {
  const Eigen::Vector3d d = to - from;
  const double len = d.norm();
  if (len < 1e-6) return false;
  dGeomRaySetLength(ray, len);
  dGeomRaySet(ray, from.x(), from.y(), from.z(), d.x() / len, d.y() / len, d.z() / len);
  struct Probe {
    dGeomID ray, target, viewer;
    bool hit = false;
  } probe{ray, target, viewer};
  auto test = [](void* data, dGeomID a, dGeomID b) {
    auto* pr = static_cast<Probe*>(data);
    if (pr->hit) return;
    dGeomID other = a == pr->ray ? b : a;
    if (other == pr->target || other == pr->viewer) return;
    dContactGeom c[1];
    if (dCollide(pr->ray, other, 1, c, sizeof(dContactGeom)) > 0) pr->hit = true;
  };
  dSpaceCollide2(ray, reinterpret_cast<dGeomID>(space), &probe, test);
  if (!probe.hit) dSpaceCollide2(ray, reinterpret_cast<dGeomID>(static_space), &probe, test);
  return probe.hit;
}

Eigen::Vector3d World::eyePosition(int avatar) const {
  const AvatarSpec& s = *impl_->avatars.at(avatar).spec;
  return impl_->avatarPosition(avatar) + impl_->forward(avatar) * (s.size.x() / 2) +
         Eigen::Vector3d(0, 0, s.size.z() / 2);
}

bool World::occludedObject(const Eigen::Vector3d& from, int object, int viewer_avatar) const {
  const Impl& m = *impl_;
  return m.occluded(from, m.objectPosition(object), m.objects.at(object).geom,
                    viewer_avatar >= 0 ? m.avatars.at(viewer_avatar).geom : nullptr);
}

bool World::occludedAvatar(const Eigen::Vector3d& from, int avatar, int viewer_avatar) const {
  const Impl& m = *impl_;
  return m.occluded(from, m.avatarPosition(avatar), m.avatars.at(avatar).geom,
                    viewer_avatar >= 0 ? m.avatars.at(viewer_avatar).geom : nullptr);
}

}  // namespace fetchworld::sim
