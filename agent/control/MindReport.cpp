#include "agent/control/MindReport.h"

#include <algorithm>
#include <ostream>
#include <sstream>

#include "agent/pln/TrajectoryPrinter.h"

namespace fetchworld::agent {
namespace {

void writeKinds(const AgentMind& mind, std::ostream& out) {
  const AtomSpace& space = mind.space();
  const auto& kinds = mind.kinds().implications();
  if (kinds.empty()) return;
  out << "\nKind-level implications, generalised from instances (strength, confidence):\n";
  for (const auto& k : kinds) {
    out << "  " << pln::shorthand(space, k.atom) << " " << k.tv.toString() << " for ";
    for (std::size_t v = 0; v < k.variables.size(); ++v) {
      out << (v ? ", " : "") << space.name(k.variables[v]) << " a " << space.name(k.kinds[v]);
    }
    out << "; from " << k.instances.size() << " instance" << (k.instances.size() == 1 ? "" : "s");
    if (k.failures > 0) out << ", " << k.failures << " failed applications";
    out << "\n";
  }
  out << "\nThe same in OpenCog's form:\n";
  for (const auto& k : kinds) out << pln::KindAbstraction::scopedAtomese(space, k);
}

void writeVariations(const AgentMind& mind, std::ostream& out) {
  const AtomSpace& space = mind.space();
  if (!mind.expectations().totals().empty()) {
    out << "\nFollowed, and the consequent did not come (times):\n";
    for (const auto& [h, n] : mind.expectations().totals()) {
      out << "  " << pln::shorthand(space, h) << " " << n << "\n";
    }
  }
  const Variations& variations = mind.variations();
  if (!variations.analogies().empty()) {
    out << "\nAnalogies between cases (pairs of implications parallel under the renaming):\n";
    for (const auto& a : variations.analogies()) {
      out << "  " << PlanVariation::describe(space, {Handle(), a.renaming}) << " " << a.pairs
          << "\n";
    }
  }
  if (!variations.triesOfAll().empty()) {
    out << "\nVariations tried, on refuted implications or carried by an analogy (tries, a failed "
           "step counting half):\n";
    for (const auto& [key, n] : variations.triesOfAll()) {
      out << "  " << pln::shorthand(space, key.first) << ": "
          << PlanVariation::describe(space, {Handle(), key.second}) << " " << n << "\n";
    }
  }
}

// What was followed but has not (or no longer) become knowledge: the
// strongest candidates for the goal, with why they fall short.
void writeCandidates(const AgentMind& mind, std::ostream& out) {
  constexpr std::size_t kShown = 12;
  const AtomSpace& space = mind.space();
  out << "\nStrongest candidates for the goal:\n";
  auto candidates = mind.miner().candidates(mind.goal());
  std::sort(candidates.begin(), candidates.end(), [](const MinedPattern* a, const MinedPattern* b) {
    return a->tv.strength() > b->tv.strength();
  });
  if (candidates.size() > kShown) candidates.resize(kShown);
  for (const MinedPattern* m : candidates) {
    std::string text;
    for (Handle e : m->elements) text += (text.empty() ? "" : ", ") + pln::shorthand(space, e);
    using Shortfall = MinedPattern::Shortfall;
    out << "  "
        << "SeqAnd(" << text << ") " << m->tv.toString() << " seen " << m->occurrences;
    if (m->elements.size() > 1 && m->shortfall != Shortfall::kTooFewCases &&
        m->shortfall != Shortfall::kNoGain) {
      out << ", lift " << m->lift;
    }
    out << " (" << shortfallText(m->shortfall) << ")\n";
  }
}

std::string summary(const AgentMind& mind) {
  const std::string goal = pln::shorthand(mind.space(), mind.goal());
  const auto& weak = mind.weakPlan();
  if (mind.following()) return "following a plan to " + goal;
  if (weak && weak->schema.steps.empty()) {
    return "exploring; no plan to " + goal +
           ", but knowledge of another case, varied: " + weak->varied->schema.toString();
  }
  if (weak) {
    return "exploring; the best plan to " + goal + " is too weak (" +
           weak->proof.rootNode().tv.toString() + "): " + weak->schema.toString();
  }
  return "exploring; no plan to " + goal + " yet";
}

void addPlan(const AgentMind& mind, wire::Mind& out) {
  constexpr std::size_t kMaxProofChars = 16000;  // within the server's 64 KiB for a Mind
  const AtomSpace& space = mind.space();
  for (const auto& step : mind.lastPlan().steps) out.add_plan(step.toString());
  out.set_running_step(static_cast<int>(mind.lastPlan().steps.size() - mind.plan().steps.size()));
  const pln::ProofTree& proof = mind.lastProof();
  if (const Handle implication = mind.planImplication()) {
    // (Its value in the proof: a kind-level one applied here has none stored.)
    out.set_rests_on(pln::shorthand(space, implication) + " " +
                     proof.nodes[proof.rootNode().premises.front()].tv.toString());
  }
  std::ostringstream trajectory;
  pln::writeTrajectory(space, proof, trajectory);
  std::string text = trajectory.str();
  if (text.size() > kMaxProofChars) text = text.substr(0, kMaxProofChars) + "\n...";
  out.set_proof(text);
}

}  // namespace

void explain(const AgentMind& mind, std::ostream& out, std::ostream* dot) {
  const AtomSpace& space = mind.space();
  out << "Learned implications (strength, confidence):\n";
  for (Handle h : space.ofType(AtomType::kPredictiveImplicationLink)) {
    const TruthValue& tv = space.truthValue(h);
    if (tv.isUnknown() || space.hasVariables(h)) continue;
    out << "  " << pln::shorthand(space, h) << " " << tv.toString() << "\n";
  }
  writeKinds(mind, out);
  writeVariations(mind, out);
  writeCandidates(mind, out);
  const pln::Schema& plan = mind.plan();
  const pln::Schema& last = mind.lastPlan();
  out << "\nCurrent plan:\n" << (plan.steps.empty() ? "  (none)\n" : plan.toString());
  out << "\nLast plan:\n" << (last.steps.empty() ? "  (none)\n" : last.toString());
  out << "\nInference trajectory of the last plan:\n";
  pln::writeTrajectory(space, mind.lastProof(), out);
  if (dot) pln::writeTrajectoryDot(space, mind.lastProof(), *dot);
}

wire::Mind publicMind(const AgentMind& mind) {
  constexpr std::size_t kBeliefs = 8;
  const AtomSpace& space = mind.space();
  wire::Mind out;
  out.set_summary(summary(mind));
  if (mind.following()) addPlan(mind, out);
  // Implications to the goal first, then the others; each by strength times confidence.
  std::vector<std::pair<double, Handle>> implications;
  for (Handle h : space.ofType(AtomType::kPredictiveImplicationLink)) {
    const TruthValue& tv = space.truthValue(h);
    if (tv.isUnknown() || space.hasVariables(h)) continue;
    const auto& outgoing = space.outgoing(h);
    const bool to_goal = outgoing.size() == 2 && outgoing[1] == mind.goal();
    implications.emplace_back(tv.strength() * tv.confidence() + (to_goal ? 1 : 0), h);
  }
  const std::size_t shown = std::min(kBeliefs, implications.size());
  std::partial_sort(implications.begin(), implications.begin() + static_cast<std::ptrdiff_t>(shown),
                    implications.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < shown; ++i) {
    const Handle h = implications[i].second;
    out.add_beliefs(pln::shorthand(space, h) + " " + space.truthValue(h).toString());
  }
  const auto& salient = mind.attention().salient();
  for (auto it = salient.rbegin(); it != salient.rend(); ++it) out.add_attending(it->first);
  (*out.mutable_counters())["atoms"] = static_cast<double>(space.size());
  (*out.mutable_counters())["implications"] = static_cast<double>(implications.size());
  (*out.mutable_counters())["events"] = static_cast<double>(mind.events().events().size());
  return out;
}

}  // namespace fetchworld::agent
