#include "agent/perception/CarriedObjects.h"

namespace fetchworld::agent {

std::vector<std::pair<std::string, std::string>> carriedObjects(const ObjectRecognizer& objects,
                                                                const CarryingOptions& options) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::vector<const PerceivedObject*> visible = objects.visible();
  for (const PerceivedObject* thing : visible) {
    if (thing == objects.held()) continue;
    const double half_height = thing->view_extent.z() / 2;
    if (thing->position.z() - half_height < options.off_floor) continue;
    for (const PerceivedObject* carrier : visible) {
      if (carrier == thing || carrier->radius <= thing->radius) continue;
      const double top = carrier->position.z() + carrier->view_extent.z() / 2;
      const double apart = (thing->position - carrier->position).head<2>().norm();
      if (thing->position.z() >= top || apart > carrier->radius + options.reach) continue;
      if ((thing->velocity - carrier->velocity).norm() > options.same_velocity) continue;
      out.emplace_back(carrier->name, thing->name);
      break;
    }
  }
  return out;
}

}  // namespace fetchworld::agent
