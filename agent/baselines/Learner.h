#pragma once
// What a baseline learner does: choose one of the actions applicable in a
// state, and learn from the reward that followed. States and actions are
// names (StateAbstraction, BaselineAgent): the learner knows nothing else.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace fetchworld::agent {

class Learner {
 public:
  virtual ~Learner() = default;
  // An index into `actions`, which is not empty.
  virtual std::size_t choose(const std::string& state, const std::vector<std::string>& actions) = 0;
  // `reward` came after `action` in `state`; then `next` with `next_actions`
  // (ignored when `terminal`: the episode ended).
  virtual void learn(const std::string& state, const std::string& action, double reward,
                     const std::string& next, const std::vector<std::string>& next_actions,
                     bool terminal) = 0;
  // (state, action) pairs with a learned value.
  virtual std::size_t tableSize() const = 0;
  // What was learned, as text: each state's best actions and their values.
  virtual void describe(std::ostream& out) const = 0;
};

}  // namespace fetchworld::agent
