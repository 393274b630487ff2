#include "agent/control/Expectations.h"

#include <algorithm>

#include "agent/pln/TrajectoryPrinter.h"
#include "common/Log.h"

namespace fetchworld::agent {

void Expectations::forget(double now) {
  std::erase_if(failed_, [&](const auto& f) { return now - f.second > options_.failure_memory; });
  std::erase_if(distrusted_,
                [&](const auto& f) { return now - f.second > options_.failure_memory; });
  std::erase_if(disappointments_,
                [&](const auto& d) { return now - d.second > options_.disappointment_memory; });
}

void Expectations::awaitGoal(Handle implication, double now) {
  if (!plan_ || plan_->implication != implication) plan_ = Awaited{implication, now};
}

void Expectations::awaitVariation(const FollowedVariation& variation, double now) {
  // (One that ends at once, over and over, is still one wait for the goal.)
  if (!variation_) variation_ = AwaitedVariation{variation, now};
}

std::vector<Handle> Expectations::stepFailed(const AtomSpace& space, const pln::ProofTree& proof,
                                             Handle tried, const std::vector<Handle>& current_facts,
                                             double now) {
  std::vector<Handle> blamed;
  bool relied_on_facts = false;
  if (proof.found) {
    // The implications that promised something of this very try are wrong this time.
    const auto& nodes = proof.nodes;
    for (const pln::ProofNode& n : nodes) {
      if (n.rule != pln::Rule::kModusPonens || n.premises.size() != 2) continue;
      const pln::ProofNode& antecedent = nodes[n.premises[1]];
      bool uses = antecedent.atom == tried;
      if (antecedent.rule == pln::Rule::kSimpleAnd ||
          antecedent.rule == pln::Rule::kSequentialAnd) {
        for (std::size_t c : antecedent.premises) uses = uses || nodes[c].atom == tried;
        // What the try's context was taken to be, from what seemed to hold,
        // was not so: for a while, plan to bring it about instead.
        for (std::size_t c : antecedent.premises) {
          const Handle fact = nodes[c].atom;
          if (!uses || nodes[c].rule != pln::Rule::kAxiom || fact == tried ||
              std::find(current_facts.begin(), current_facts.end(), fact) == current_facts.end()) {
            continue;
          }
          distrusted_.emplace_back(fact, now);
          relied_on_facts = true;
        }
      }
      const Handle h = nodes[n.premises[0]].atom;
      if (uses && std::find(blamed.begin(), blamed.end(), h) == blamed.end()) {
        blamed.push_back(h);
        disappointed(space, h, now, "a step of the plan failed");
      }
    }
  }
  // Otherwise plan again without what just failed, for a while.
  if (!relied_on_facts) failed_.emplace_back(tried, now);
  return blamed;
}

void Expectations::disappointed(const AtomSpace& space, Handle implication, double now,
                                const char* why) {
  FW_LOG(kDebug, "agent") << "t=" << now << " " << why << ": " << pln::shorthand(space, implication)
                          << " " << space.truthValue(implication).toString();
  disappointments_.emplace_back(implication, now);
  totals_[implication] += 1.0;
  last_disappointed_[implication] = now;
}

bool Expectations::inDoubt(Handle implication) const {
  const auto d = last_disappointed_.find(implication);
  if (d == last_disappointed_.end()) return false;
  const auto f = last_fulfilled_.find(implication);
  return f == last_fulfilled_.end() || f->second < d->second;
}

bool Expectations::distrusted(Handle fact) const {
  return std::any_of(distrusted_.begin(), distrusted_.end(),
                     [&](const auto& d) { return d.first == fact; });
}

std::vector<Handle> Expectations::failedTries() const {
  std::vector<Handle> out;
  for (const auto& f : failed_) out.push_back(f.first);
  return out;
}

std::unordered_map<Handle, double> Expectations::recent() const {
  std::unordered_map<Handle, double> out;
  for (const auto& [h, t] : disappointments_) out[h] += 1.0;
  return out;
}

}  // namespace fetchworld::agent
