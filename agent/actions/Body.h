#pragma once
// The body's side of an agent configuration (agent/data/agent.json): how it
// perceives (object prototypes, perceptual predicates) and what it can do
// (its action vocabulary). agentd's mind and the baseline learners share it,
// so that both perceive and act alike.

#include <string>

#include "agent/actions/ActionVocabulary.h"
#include "agent/perception/PerceptualPredicates.h"
#include "agent/perception/Prototypes.h"
#include "common/ConfigReader.h"

namespace fetchworld::agent {

struct Body {
  PrototypeSet prototypes;
  PredicateSet predicates;
  ActionVocabulary actions;

  // The "prototypes", "predicates" (files, relative to `dir`) and "actions"
  // of an agent configuration; its other keys are left to its reader.
  static Body read(const ConfigReader& reader, const std::string& dir);
  // The same from the agent configuration file `path`.
  static Body load(const std::string& path);
};

// The folder of `path`, against which the files it names are resolved.
std::string folderOf(const std::string& path);
// `file` named in a file of `dir`: relative to it, unless absolute.
std::string resolvedIn(const std::string& dir, const std::string& file);

}  // namespace fetchworld::agent
