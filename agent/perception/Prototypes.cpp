#include "agent/perception/Prototypes.h"

#include <algorithm>

#include "agent/atoms/AtomSpace.h"
#include "common/ConfigReader.h"

namespace fetchworld::agent {
namespace {

Range range(const ConfigReader& r, const std::string& key) {
  Range out;
  if (!r.has(key)) return out;
  const auto& v = r.json().at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() ||
      v[0].get<double>() > v[1].get<double>()) {
    r.fail(key, "expected [low, high] with low <= high");
  }
  out.low = v[0].get<double>();
  out.high = v[1].get<double>();
  return out;
}

}  // namespace

bool Prototype::matches(const ShapeFeatures& f) const {
  if (!roundness.contains(f.roundness) || !facets.contains(f.facets) || !size.contains(f.size) ||
      !height.contains(f.height)) {
    return false;
  }
  return !colour || (f.colour - *colour).cwiseAbs().maxCoeff() <= colour_tolerance;
}

std::string PrototypeSet::classify(const ShapeFeatures& f) const {
  for (const Prototype& p : prototypes) {
    if (p.matches(f)) return p.kind;
  }
  return "";
}

std::vector<std::string> PrototypeSet::kinds() const {
  std::vector<std::string> out;
  for (const Prototype& p : prototypes) {
    if (std::find(out.begin(), out.end(), p.kind) == out.end()) out.push_back(p.kind);
  }
  return out;
}

PrototypeSet PrototypeSet::parse(const std::string& json_text, const std::string& source) {
  const nlohmann::json doc = ConfigReader::parseObject(json_text, source);
  const ConfigReader r(doc, source);
  r.allowOnly({"comment", "environment_size", "prototypes"});
  PrototypeSet set;
  set.environment_size = r.number("environment_size", set.environment_size);
  if (!(set.environment_size > 0)) r.fail("environment_size", "expected a positive number");
  for (const ConfigReader& p : r.array("prototypes")) {
    p.allowOnly({"kind", "roundness", "facets", "size", "height", "colour", "colour_tolerance",
                 "properties"});
    Prototype proto;
    proto.kind = p.string("kind");
    if (proto.kind.empty()) p.fail("kind", "expected a non-empty name");
    proto.roundness = range(p, "roundness");
    proto.facets = range(p, "facets");
    proto.size = range(p, "size");
    proto.height = range(p, "height");
    if (p.has("colour")) proto.colour = p.vec3("colour").cast<float>();
    proto.colour_tolerance = static_cast<float>(p.number("colour_tolerance", 0.15));
    if (p.has("properties")) {
      const auto& v = p.json().at("properties");
      if (!v.is_array()) p.fail("properties", "expected an array of names");
      for (const auto& e : v) {
        if (!e.is_string() || e.get<std::string>().empty()) {
          p.fail("properties", "expected an array of non-empty names");
        }
        proto.properties.push_back(e.get<std::string>());
      }
    }
    set.prototypes.push_back(std::move(proto));
  }
  if (set.prototypes.empty()) r.fail("prototypes", "expected at least one prototype");
  return set;
}

void addKindProperties(AtomSpace& space, const PrototypeSet& prototypes) {
  for (const Prototype& p : prototypes.prototypes) {
    const Handle kind = space.addNode(AtomType::kConceptNode, p.kind);
    for (const auto& property : p.properties) {
      const Handle is = space.addLink(AtomType::kInheritanceLink,
                                      {kind, space.addNode(AtomType::kConceptNode, property)});
      space.setTruthValue(is, {1.0, 0.9});
    }
  }
}

PrototypeSet PrototypeSet::load(const std::string& path) {
  return parse(ConfigReader::readFile(path), path);
}

}  // namespace fetchworld::agent
