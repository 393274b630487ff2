#include "agent/actions/Body.h"

namespace fetchworld::agent {

std::string folderOf(const std::string& path) {
  return path.find('/') == std::string::npos ? std::string(".")
                                             : path.substr(0, path.find_last_of('/'));
}

std::string resolvedIn(const std::string& dir, const std::string& file) {
  return file.empty() || file[0] == '/' ? file : dir + "/" + file;
}

Body Body::read(const ConfigReader& r, const std::string& dir) {
  Body b;
  b.prototypes = PrototypeSet::load(resolvedIn(dir, r.string("prototypes")));
  b.predicates = PredicateSet::load(resolvedIn(dir, r.string("predicates")));
  b.actions = ActionVocabulary::load(r, "actions");
  return b;
}

Body Body::load(const std::string& path) {
  const nlohmann::json doc = ConfigReader::parseObject(ConfigReader::readFile(path), path);
  return read(ConfigReader(doc, path), folderOf(path));
}

}  // namespace fetchworld::agent
