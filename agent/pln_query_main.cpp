// pln-query: runs the backward chainer on Atomese knowledge files and prints
// the plan, the inference trajectory and the chainer's statistics.
#include <fstream>
#include <iostream>

#include "agent/atoms/Atomese.h"
#include "agent/control/AgentConfig.h"
#include "agent/perception/Prototypes.h"
#include "agent/pln/BackwardChainer.h"
#include "agent/pln/KindAbstraction.h"
#include "agent/pln/Schematizer.h"
#include "agent/pln/TrajectoryPrinter.h"
#include "agent/pln/rules/Rules.h"
#include "common/CommandLine.h"
#include "common/ConfigReader.h"
#include "common/DataPaths.h"
#include "common/Log.h"

namespace po = boost::program_options;
using namespace fetchworld;
using namespace fetchworld::agent;

namespace {

// Kind-level knowledge for the objects `names` at hand, in `o`'s context, as
// agentd plans; false (with a message) when one is no known object.
bool applyKinds(AtomSpace& space, const std::vector<std::string>& names,
                const std::string& prototypes_path, Handle target, pln::ChainerOptions& o) {
  const PrototypeSet prototypes = PrototypeSet::load(prototypes_path);
  addKindProperties(space, prototypes);
  pln::KindAbstraction kinds(prototypes.kinds());
  kinds.update(space);
  std::vector<Handle> at_hand;
  for (const auto& name : names) {
    const Handle x = space.findNode(AtomType::kConceptNode, name);
    if (!x || !kinds.kindOf(space, x)) {
      std::cerr << "pln-query: --at-hand " << name
                << ": no such object (a ConceptNode with an InheritanceLink to a kind)\n";
      return false;
    }
    at_hand.push_back(x);
  }
  const std::size_t applied = kinds.instantiate(space, at_hand, {target}, o.context);
  kinds.leaveOutAbsent(space, at_hand, o.action_predicate, o.context);
  std::cout << "kinds: " << kinds.implications().size() << " kind-level implications, " << applied
            << " applied to the objects at hand\n";
  o.require_action = true;
  return true;
}

int prove(AtomSpace& space, Handle target, const pln::ChainerOptions& o, const std::string& dot) {
  pln::BackwardChainer chainer(space, o);
  const pln::ProofTree proof = chainer.prove(target);
  const auto& st = chainer.stats();
  std::cout << "target: " << pln::shorthand(space, target) << "\n";
  std::cout << "rules: "
            << pln::rules::ruleIds(o.rule_set ? *o.rule_set : pln::rules::planningRules()) << "\n";
  std::cout << "chainer: " << st.steps << " steps, " << st.goals << " goals, " << st.seconds * 1e3
            << " ms" << (st.budget_exhausted ? ", budget exhausted" : "") << "\n";
  if (!proof.found) {
    std::cout << "no proof found\n";
    return kExitFailure;
  }
  const pln::ProofNode& root = proof.rootNode();
  std::cout << "result: " << pln::shorthand(space, root.atom) << " " << root.tv.toString() << "\n";
  if (root.acts) std::cout << "\nplan:\n" << pln::schematize(space, proof).toString();
  std::cout << "\ntrajectory:\n";
  pln::writeTrajectory(space, proof, std::cout);
  // (--proofs all) The others: what the result is not already written as.
  std::vector<std::size_t> others;
  for (std::size_t i : proof.alternatives) {
    const pln::ProofNode& n = proof.nodes[i];
    if (n.rule != root.rule || n.premises != root.premises) others.push_back(i);
  }
  if (o.all_proofs) std::cout << "\nother proofs of the target: " << others.size() << "\n";
  for (std::size_t i = 0; i < others.size(); ++i) {
    pln::ProofTree one = proof;
    one.root = others[i];
    std::cout << "\nproof " << i + 2 << ":\n";
    pln::writeTrajectory(space, one, std::cout);
  }
  if (!dot.empty()) {
    std::ofstream out(dot);
    pln::writeTrajectoryDot(space, proof, out);
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  const pln::ChainerOptions defaults;
  options.add_options()("kb", po::value<std::vector<std::string>>()->composing(),
                        "Atomese file(s) to load (repeatable)")(
      "target", po::value<std::string>(),
      "the atom to prove, in Atomese (default: the goal of --config); an implication with a "
      "VariableNode antecedent asks for the action sequence that fills it")(
      "config", po::value<std::string>()->default_value(dataFile("agent/agent.json")),
      "the agent configuration whose goal is the default target")(
      "max-steps", po::value<std::size_t>()->default_value(defaults.max_steps),
      "chainer step budget")("max-seconds",
                             po::value<double>()->default_value(defaults.max_seconds),
                             "chainer time budget")(
      "dot", po::value<std::string>(), "also write the trajectory as Graphviz DOT to this file")(
      "at-hand", po::value<std::vector<std::string>>()->composing(),
      "an object at hand (repeatable): plan with kind-level knowledge, generalised from the "
      "instance implications, for these objects, and leave out actions on known objects not at "
      "hand, as agentd does")(
      "prototypes", po::value<std::string>()->default_value(dataFile("agent/prototypes.json")),
      "the kinds and their properties, with --at-hand")(
      "rules", po::value<std::string>(),
      "the rules to use, comma-separated: all, planning, or rule ids (axiom, deduction, "
      "inversion, ...; an unknown one lists them). Default: planning (agentd's) for a plan (the "
      "goal of --config, an implication with a VariableNode antecedent, or --at-hand), all for "
      "any other target")(
      "proofs", po::value<std::string>()->default_value("best"),
      "best: the best proof of the target (revised with its stored value); all: also every proof "
      "of the target found, best first")(
      "max-depth", po::value<std::size_t>()->default_value(defaults.max_depth),
      "goals more than this many sub-goals below the target are not expanded (0: no limit)");
  po::variables_map vm;
  if (auto exit = parseCommandLine(argc, argv, "pln-query",
                                   "Backward chaining with PLN over Atomese knowledge files.",
                                   options, vm)) {
    return *exit;
  }
  if (!vm.count("kb")) {
    std::cerr << "pln-query: give at least one --kb file\n";
    return kExitUsage;
  }
  try {
    AtomSpace space;
    for (const auto& path : vm["kb"].as<std::vector<std::string>>()) loadAtomeseFile(space, path);
    const std::string target = vm.count("target")
                                   ? vm["target"].as<std::string>()
                                   : AgentConfig::load(vm["config"].as<std::string>()).goal;
    const auto targets = readAtomese(space, target, "--target");
    if (targets.size() != 1) {
      std::cerr << "pln-query: --target must be exactly one atom\n";
      return kExitUsage;
    }
    const Handle t = targets[0];
    const bool plan = !vm.count("target") || vm.count("at-hand") ||
                      (isImplication(space.type(t)) &&
                       space.type(space.outgoing(t, 0)) == AtomType::kVariableNode);
    // A plan is searched for as agentd does; any other target is a PLN query.
    pln::ChainerOptions o = plan ? pln::ChainerOptions{} : pln::ChainerOptions::query();
    std::vector<pln::rules::RuleStep> chosen;
    if (vm.count("rules")) {
      try {
        chosen = pln::rules::selectRules(vm["rules"].as<std::string>());
      } catch (const std::invalid_argument& e) {
        std::cerr << "pln-query: --rules: " << e.what() << "\n";
        return kExitUsage;
      }
      o.rule_set = &chosen;
    }
    const std::string proofs = vm["proofs"].as<std::string>();
    if (proofs != "best" && proofs != "all") {
      std::cerr << "pln-query: --proofs must be best or all, not '" << proofs << "'\n";
      return kExitUsage;
    }
    o.all_proofs = proofs == "all";
    o.max_depth = vm["max-depth"].as<std::size_t>();
    o.max_steps = vm["max-steps"].as<std::size_t>();
    o.max_seconds = vm["max-seconds"].as<double>();
    if (vm.count("at-hand") && !applyKinds(space, vm["at-hand"].as<std::vector<std::string>>(),
                                           vm["prototypes"].as<std::string>(), t, o)) {
      return kExitUsage;
    }
    return prove(space, t, o, vm.count("dot") ? vm["dot"].as<std::string>() : "");
  } catch (const AtomeseError& e) {
    FW_LOG(kError, "pln-query") << e.what();
    return kExitUsage;
  } catch (const ConfigError& e) {
    FW_LOG(kError, "pln-query") << e.what();
    return kExitUsage;
  } catch (const std::exception& e) {
    FW_LOG(kError, "pln-query") << e.what();
    return kExitFailure;
  }
}
