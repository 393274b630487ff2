#include "agent/baselines/QLearner.h"

#include <algorithm>
#include <cassert>
#include <iomanip>
#include <ostream>
#include <vector>

namespace fetchworld::agent {

double QLearner::value(const std::string& state, const std::string& action) const {
  const auto s = q_.find(state);
  if (s == q_.end()) return options_.initial_value;
  const auto a = s->second.find(action);
  return a == s->second.end() ? options_.initial_value : a->second;
}

std::size_t QLearner::choose(const std::string& state, const std::vector<std::string>& actions) {
  assert(!actions.empty());
  if (std::uniform_real_distribution<double>(0, 1)(rng_) < options_.epsilon) {
    return std::uniform_int_distribution<std::size_t>(0, actions.size() - 1)(rng_);
  }
  std::vector<std::size_t> best;
  double best_value = 0;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const double v = value(state, actions[i]);
    if (best.empty() || v > best_value) {
      best = {i};
      best_value = v;
    } else if (v == best_value) {
      best.push_back(i);
    }
  }
  return best[std::uniform_int_distribution<std::size_t>(0, best.size() - 1)(rng_)];
}

void QLearner::learn(const std::string& state, const std::string& action, double reward,
                     const std::string& next, const std::vector<std::string>& next_actions,
                     bool terminal) {
  double future = 0;
  if (!terminal && !next_actions.empty()) {
    future = value(next, next_actions.front());
    for (const auto& a : next_actions) future = std::max(future, value(next, a));
  }
  const double old = value(state, action);
  q_[state][action] = old + options_.alpha * (reward + options_.gamma * future - old);
}

std::size_t QLearner::tableSize() const {
  std::size_t n = 0;
  for (const auto& [state, actions] : q_) n += actions.size();
  return n;
}

void QLearner::describe(std::ostream& out) const {
  out << "Q-learning (alpha " << options_.alpha << ", gamma " << options_.gamma << ", epsilon "
      << options_.epsilon << "): " << q_.size() << " states, " << tableSize()
      << " state-action values\n";
  for (const auto& [state, actions] : q_) {
    std::vector<std::pair<std::string, double>> sorted(actions.begin(), actions.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    out << "[" << state << "]\n";
    for (std::size_t i = 0; i < sorted.size() && i < 3; ++i) {
      out << "  " << std::fixed << std::setprecision(3) << sorted[i].second << "  "
          << sorted[i].first << "\n";
    }
    out << std::defaultfloat;
  }
}

}  // namespace fetchworld::agent
