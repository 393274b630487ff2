#pragma once
// Fills wire::Percept messages from a World: polygon vision, object vision,
// avatars, proprioception and what an avatar sensed. Reads the World only.

#include <cstdint>
#include <vector>

#include "fetchworld.pb.h"
#include "simserver/world/Mesh.h"
#include "simserver/world/World.h"

namespace fetchworld::sim {

class PerceptBuilder {
 public:
  explicit PerceptBuilder(const World& world);

  // Every polygon `viewer` can see: in range, inside its field of view,
  // facing it, and (when the world enables occlusion) not behind another body.
  void addPolygonVision(int viewer, wire::Percept& out) const;
  // The objects `viewer` can see, under ids that are opaque unless
  // `names` is set; viewer -1 sees every object.
  void addObjectVision(int viewer, bool names, std::uint64_t id_salt, wire::Percept& out) const;
  // The avatars `viewer` can see (itself not included), under opaque ids
  // unless `names` is set; viewer -1 sees every avatar.
  void addAvatars(int viewer, bool names, std::uint64_t id_salt, wire::Percept& out) const;
  // Every avatar by name, for teachers and observers.
  void addAvatars(wire::Percept& out) const { addAvatars(-1, true, 0, out); }
  // The avatar's own state; with `ids`, also the held object's id (its name
  // when `names` is set).
  void addProprioception(int avatar, wire::Percept& out, bool ids = false, bool names = false,
                         std::uint64_t id_salt = 0) const;

  // The id an agent session sees for an object, or an avatar, under the given salt.
  static std::string opaqueId(std::uint64_t salt, int object);
  static std::string opaqueAvatarId(std::uint64_t salt, int avatar);

 private:
  bool inView(const Eigen::Vector3d& eye, const Eigen::Vector3d& forward,
              const Eigen::Vector3d& point, double radius) const;
  void addBody(const Mesh& mesh, const BodyState& state, const Eigen::Vector3f& colour,
               const Eigen::Vector3d& eye, wire::Percept& out) const;

  const World& world_;
  std::vector<Mesh> object_meshes_;
  std::vector<Mesh> avatar_meshes_;
  std::vector<double> object_radii_;  // bounding sphere radius
  std::vector<double> avatar_radii_;
  Mesh room_;  // the floor and the walls' inner faces, in world coordinates
  double cos_half_fov_;
};

}  // namespace fetchworld::sim
