#include "agent/pln/KindAbstraction.h"

#include <algorithm>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>

#include "agent/atoms/Atomese.h"
#include "agent/pln/Formulas.h"
#include "agent/pln/Unifier.h"

namespace fetchworld::agent::pln {

KindAbstraction::KindAbstraction(std::vector<std::string> kinds, AbstractionParameters parameters)
    : kinds_(kinds.begin(), kinds.end()), parameters_(parameters) {}

bool KindAbstraction::isKind(const AtomSpace& space, Handle h) const {
  return space.type(h) == AtomType::kConceptNode && kinds_.count(space.name(h)) > 0;
}

Handle KindAbstraction::kindOf(const AtomSpace& space, Handle instance) const {
  if (space.type(instance) != AtomType::kConceptNode || isKind(space, instance)) return Handle();
  const auto& in = space.incoming(instance);
  for (auto it = in.rbegin(); it != in.rend(); ++it) {
    if (space.type(*it) != AtomType::kInheritanceLink) continue;
    const auto& out = space.outgoing(*it);
    if (out.size() != 2 || out[0] != instance || !isKind(space, out[1])) continue;
    const TruthValue& tv = space.truthValue(*it);
    if (!tv.isUnknown() && tv.strength() >= 0.5) return out[1];
  }
  return Handle();
}

double KindAbstraction::inheritance(const AtomSpace& space, Handle a, Handle b) const {
  if (a == b) return 1.0;
  const auto properties = [&](Handle kind) {
    std::vector<std::string> out;
    for (Handle l : space.incoming(kind)) {
      if (space.type(l) != AtomType::kInheritanceLink) continue;
      const auto& o = space.outgoing(l);
      const TruthValue& tv = space.truthValue(l);
      if (o.size() == 2 && o[0] == kind && !isKind(space, o[1]) && !tv.isUnknown() &&
          tv.strength() >= 0.5 && space.isNode(o[1])) {
        out.push_back(space.name(o[1]));
      }
    }
    return out;
  };
  return intensionalInheritance(properties(a), properties(b));
}

const KindAbstraction::Form& KindAbstraction::formOf(AtomSpace& space, Handle implication) {
  if (auto it = forms_.find(implication); it != forms_.end()) return it->second;
  Form form;
  std::unordered_map<Handle, Handle> variable_of;
  std::unordered_map<Handle, int> per_kind;
  std::function<void(Handle)> walk = [&](Handle h) {
    if (space.isNode(h)) {
      if (variable_of.count(h)) return;
      const Handle kind = kindOf(space, h);
      if (!kind) return;
      // $ball, then $ball2 for a second ball in the same implication.
      const int n = ++per_kind[kind];
      const std::string name = "$" + space.name(kind) + (n > 1 ? std::to_string(n) : "");
      const Handle v = space.addNode(AtomType::kVariableNode, name);
      variable_of.emplace(h, v);
      form.values.push_back(h);
      form.variables.push_back(v);
      form.kinds.push_back(kind);
      return;
    }
    for (Handle o : space.outgoing(h)) walk(o);
  };
  walk(implication);
  if (!form.variables.empty()) form.atom = replaced(space, implication, variable_of);
  return forms_.emplace(implication, std::move(form)).first->second;
}

const std::vector<Handle>& KindAbstraction::nodesOf(const AtomSpace& space, Handle link) {
  auto [it, fresh] = nodes_of_.try_emplace(link);
  if (fresh) {
    std::vector<Handle> frontier = {link};
    while (!frontier.empty()) {
      const Handle h = frontier.back();
      frontier.pop_back();
      if (space.isNode(h)) {
        if (std::find(it->second.begin(), it->second.end(), h) == it->second.end()) {
          it->second.push_back(h);
        }
        continue;
      }
      for (Handle o : space.outgoing(h)) frontier.push_back(o);
    }
  }
  return it->second;
}

void KindAbstraction::update(AtomSpace& space) {
  // The instance implications: those with a truth value and no variable.
  // (formOf adds atoms of these types: only those there before are instances.)
  // (An atom never gains or loses a variable: the ground ones are read once.)
  constexpr AtomType kTypes[] = {AtomType::kPredictiveImplicationLink, AtomType::kImplicationLink};
  std::vector<Handle> instances;
  for (std::size_t t = 0; t < std::size(kTypes); ++t) {
    const auto& all = space.ofType(kTypes[t]);
    for (; ground_read_[t] < all.size(); ++ground_read_[t]) {
      if (!space.hasVariables(all[ground_read_[t]])) ground_[t].push_back(all[ground_read_[t]]);
    }
    for (Handle h : ground_[t]) {
      if (!space.truthValue(h).isUnknown()) instances.push_back(h);
    }
  }
  const auto scoped = [&] {
    for (AtomType type :
         {AtomType::kPredictiveImplicationScopeLink, AtomType::kImplicationScopeLink}) {
      for (Handle h : space.ofType(type)) {
        if (!space.truthValue(h).isUnknown()) return true;
      }
    }
    return false;
  }();
  // The same instances make the same kind-level implications: only their
  // truth values are derived again (they change with every frame's evidence).
  if (scoped || instances != instances_) {
    instances_ = std::move(instances);
    indexConsequents(space);
    implications_.clear();
    by_atom_.clear();
    for (Handle h : instances_) {
      const Form& form = formOf(space, h);
      if (!form.atom) continue;
      auto [it, inserted] = by_atom_.try_emplace(form.atom, implications_.size());
      if (inserted) {
        implications_.push_back({form.atom, form.variables, form.kinds, {}, {}, {}, 0});
        implications_.back().sources.resize(form.variables.size());
      }
      KindImplication& k = implications_[it->second];
      k.instances.push_back(h);
      for (std::size_t v = 0; v < form.values.size(); ++v) {
        auto& sources = k.sources[v];
        if (std::find(sources.begin(), sources.end(), form.values[v]) == sources.end()) {
          sources.push_back(form.values[v]);
        }
      }
    }
  }
  std::vector<TruthValue> evidence;
  for (KindImplication& k : implications_) {
    evidence.clear();
    for (Handle h : k.instances) evidence.push_back(space.truthValue(h));
    k.tv = generalisation(evidence, parameters_.generalisation_prior);
    k.failures = 0;
  }
  // Kind-level knowledge as OpenCog writes it, revised with what was derived.
  if (scoped) {
    for (AtomType type :
         {AtomType::kPredictiveImplicationScopeLink, AtomType::kImplicationScopeLink}) {
      const std::size_t count = space.ofType(type).size();
      for (std::size_t i = 0; i < count; ++i) {
        const Handle h = space.ofType(type)[i];
        if (space.truthValue(h).isUnknown()) continue;
        KindImplication stated;
        if (!readScoped(space, h, stated)) continue;
        auto [it, inserted] = by_atom_.try_emplace(stated.atom, implications_.size());
        if (inserted) {
          implications_.push_back(std::move(stated));
        } else {
          auto& k = implications_[it->second];
          k.tv = revision(k.tv, stated.tv);
        }
      }
    }
  }
  applyFailures();
}

void KindAbstraction::indexConsequents(const AtomSpace& space) {
  // Implications are learned, rarely unlearned: most often only the new ones are read.
  const std::size_t still = static_cast<std::size_t>(std::count_if(
      instances_.begin(), instances_.end(), [&](Handle h) { return indexed_.count(h) > 0; }));
  if (still != indexed_.size()) {
    indexed_.clear();
    consequents_of_.clear();
  }
  for (Handle h : instances_) {
    if (!indexed_.insert(h).second) continue;
    const Handle consequent = space.outgoing(h, 1);
    for (Handle node : nodesOf(space, h)) {
      auto& mine = consequents_of_[node];
      if (std::find(mine.begin(), mine.end(), consequent) == mine.end()) mine.push_back(consequent);
    }
  }
}

void KindAbstraction::applyFailures() {
  for (KindImplication& k : implications_) {
    if (auto f = failures_.find(k.atom); f != failures_.end()) {
      k.failures = f->second;
      k.tv = withFailures(k.tv, k.failures);
    }
  }
}

bool KindAbstraction::readScoped(AtomSpace& space, Handle scope, KindImplication& out) const {
  const auto& o = space.outgoing(scope);
  std::vector<Handle> variables;
  const Handle declared = o.front();
  const auto declare = [&](Handle d) {
    if (space.type(d) == AtomType::kVariableNode) {
      variables.push_back(d);
      return true;
    }
    // Typed: only instances, ConceptNodes, are bound to kinds.
    if (space.type(d) != AtomType::kTypedVariableLink ||
        space.name(space.outgoing(d, 1)) != "ConceptNode") {
      return false;
    }
    variables.push_back(space.outgoing(d, 0));
    return true;
  };
  if (space.type(declared) == AtomType::kVariableList) {
    for (Handle d : space.outgoing(declared)) {
      if (!declare(d)) return false;
    }
  } else if (!declare(declared)) {
    return false;
  }
  // P is an AndLink of an InheritanceLink to a kind for each variable and the rest.
  const Handle p = o[o.size() - 2], q = o.back();
  if (space.type(p) != AtomType::kAndLink) return false;
  std::vector<Handle> kinds(variables.size()), rest;
  for (Handle c : space.outgoing(p)) {
    const auto& io = space.outgoing(c);
    const auto v = std::find(variables.begin(), variables.end(),
                             space.type(c) == AtomType::kInheritanceLink ? io[0] : Handle());
    if (v != variables.end() && isKind(space, io[1])) {
      kinds[static_cast<std::size_t>(v - variables.begin())] = io[1];
    } else {
      rest.push_back(c);
    }
  }
  if (rest.empty() || std::find(kinds.begin(), kinds.end(), Handle()) != kinds.end()) return false;
  const Handle body = rest.size() == 1 ? rest.front() : space.addLink(AtomType::kAndLink, rest);
  const AtomType type = space.type(scope) == AtomType::kImplicationScopeLink
                            ? AtomType::kImplicationLink
                            : AtomType::kPredictiveImplicationLink;
  out = {space.addLink(type, {body, q}), variables, kinds, {}, {}, space.truthValue(scope), 0};
  return true;
}

std::string KindAbstraction::scopedAtomese(const AtomSpace& space, const KindImplication& k) {
  const bool predictive = space.type(k.atom) == AtomType::kPredictiveImplicationLink;
  std::ostringstream out;
  out << (predictive ? "(PredictiveImplicationScopeLink " : "(ImplicationScopeLink ")
      << tvText(k.tv) << "\n  (VariableList";
  for (Handle v : k.variables) {
    out << " (TypedVariableLink " << toAtomese(space, v) << " (TypeNode \"ConceptNode\"))";
  }
  out << ")\n";
  if (predictive) out << "  (TimeNode \"0\")\n";
  out << "  (AndLink";
  for (std::size_t i = 0; i < k.variables.size(); ++i) {
    out << "\n    (InheritanceLink " << toAtomese(space, k.variables[i]) << " "
        << toAtomese(space, k.kinds[i]) << ")";
  }
  out << "\n    " << toAtomese(space, space.outgoing(k.atom, 0)) << ")\n  "
      << toAtomese(space, space.outgoing(k.atom, 1)) << ")\n";
  return out.str();
}

std::size_t KindAbstraction::instantiate(AtomSpace& space, const std::vector<Handle>& instances,
                                         const std::vector<Handle>& outcomes, Overlay& context,
                                         const LooksAlike& looks_alike) {
  instantiated_from_.clear();
  // The instances at hand, each with its kind and InheritanceLink.
  struct At {
    Handle node, kind, membership;
  };
  std::vector<At> at;
  for (Handle x : instances) {
    const Handle kind = kindOf(space, x);
    if (kind) at.push_back({x, kind, space.findLink(AtomType::kInheritanceLink, {x, kind})});
  }
  // What each instance is known to lead to: the outcomes of the implications
  // with a truth value it is in. A kind whose instances at hand lead to
  // different outcomes is one the world tells apart (a red ball rewarded, a
  // blue one punished): what is known of its instances stays with them.
  // (An implication leads an instance there when the instance is in it.)
  std::unordered_map<Handle, std::vector<std::size_t>> here;  // instance node -> where in `at`
  for (std::size_t i = 0; i < at.size(); ++i) here[at[i].node].push_back(i);
  std::vector<std::vector<Handle>> leads_to(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const auto found = consequents_of_.find(at[i].node);
    if (found == consequents_of_.end()) continue;
    for (Handle consequent : found->second) {
      if (std::find(outcomes.begin(), outcomes.end(), consequent) != outcomes.end()) {
        leads_to[i].push_back(consequent);
      }
    }
  }
  for (auto& outcomes_of : leads_to) std::sort(outcomes_of.begin(), outcomes_of.end());
  std::unordered_set<Handle> told_apart;
  for (std::size_t i = 0; i < at.size(); ++i) {
    for (std::size_t j = i + 1; j < at.size(); ++j) {
      if (at[i].kind == at[j].kind && !leads_to[i].empty() && !leads_to[j].empty() &&
          leads_to[i] != leads_to[j]) {
        told_apart.insert(at[i].kind);
      }
    }
  }
  std::vector<bool> experienced(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    experienced[i] = !leads_to[i].empty() && told_apart.count(at[i].kind) > 0;
  }
  // For a variable of a kind, the instances at hand it may stand for, with
  // how much of its kind theirs inherits: the same for every implication.
  // By analogy only where the kind itself is not at hand (a stick where
  // there is no ball; not a can beside a ball).
  using Candidates = std::vector<std::pair<std::size_t, double>>;
  std::unordered_map<Handle, Candidates> of_kind;
  const auto candidatesOf = [&](Handle kind) -> const Candidates& {
    auto [it, fresh] = of_kind.try_emplace(kind);
    if (!fresh) return it->second;
    const bool own_kind =
        std::any_of(at.begin(), at.end(), [&](const At& x) { return x.kind == kind; });
    std::map<Handle, double> inherits;  // by kind at hand
    for (std::size_t i = 0; i < at.size(); ++i) {
      if (experienced[i] || (own_kind && at[i].kind != kind)) continue;
      auto [known, first] = inherits.try_emplace(at[i].kind, 0.0);
      if (first) known->second = inheritance(space, at[i].kind, kind);
      if (known->second >= parameters_.min_inheritance) it->second.push_back({i, known->second});
    }
    return it->second;
  };
  // Whether two instances at hand look alike, asked once a call (-1: not yet).
  std::vector<signed char> alike(at.size() * at.size(), -1);
  const auto lookAlike = [&](std::size_t a, std::size_t b) {
    signed char& known = alike[a * at.size() + b];
    if (known < 0) known = looks_alike(at[a].node, at[b].node) ? 1 : 0;
    return known == 1;
  };
  std::size_t made = 0;
  // (Buffers for every implication.)
  std::vector<Candidates> candidates;
  std::vector<std::size_t> originals, chosen;
  std::vector<Handle> key;
  for (const KindImplication& k : implications_) {
    if (k.tv.isUnknown()) continue;
    // Each variable's candidates, with how much of its kind theirs inherits.
    candidates.resize(k.variables.size());
    for (auto& c : candidates) c.clear();
    bool none = false;
    for (std::size_t v = 0; v < k.variables.size() && !none; ++v) {
      const Candidates& of_its_kind = candidatesOf(k.kinds[v]);
      if (of_its_kind.empty()) {
        none = true;
        break;
      }
      // The instances it came from that are at hand: the look of the thing meant.
      originals.clear();
      if (looks_alike && v < k.sources.size()) {
        for (Handle s : k.sources[v]) {
          if (auto h = here.find(s); h != here.end()) originals.push_back(h->second.front());
        }
      }
      for (const auto& candidate : of_its_kind) {
        const std::size_t i =
            candidate.first;  // (no structured binding: clang 14 cannot capture one)
        const bool unlike =
            !originals.empty() && std::none_of(originals.begin(), originals.end(), [&](auto o) {
              return at[o].node == at[i].node || lookAlike(o, i);
            });
        if (!unlike) candidates[v].push_back(candidate);
      }
      none = candidates[v].empty();
    }
    if (none) continue;
    // Distinct instances for distinct variables, as in the instances generalised.
    chosen.clear();
    std::size_t bindings = 0;
    // (Recursive through `self`: no std::function to allocate per implication.)
    const auto bind = [&](const auto& self, std::size_t v, double w) -> void {
      if (bindings >= parameters_.max_bindings) return;
      if (v == k.variables.size()) {
        ++bindings;
        // Bound back to the instances of its one instance implication: that
        // implication, known of these instances themselves (so not applied).
        if (k.instances.size() == 1 && k.sources.size() == chosen.size() &&
            std::equal(chosen.begin(), chosen.end(), k.sources.begin(),
                       [&](std::size_t c, const std::vector<Handle>& s) {
                         return s.size() == 1 && s.front() == at[c].node;
                       })) {
          return;
        }
        key.assign(1, k.atom);
        for (std::size_t c : chosen) key.push_back(at[c].node);
        // The same binding gives the same atom: built once, not every planning.
        auto cached = grounds_.find(key);
        if (cached == grounds_.end()) {
          Bindings values;
          for (std::size_t j = 0; j < chosen.size(); ++j) {
            values.emplace(k.variables[j], at[chosen[j]].node);
          }
          cached = grounds_.emplace(key, substitute(space, k.atom, values)).first;
        }
        const Handle ground = cached->second;
        // What is known of these instances themselves is not overridden.
        if (!space.truthValue(ground).isUnknown()) return;
        TruthValue tv = kindInstantiation(k.tv, w);
        if (tv.isUnknown()) return;
        // Where it was followed for these very instances and disappointed.
        if (auto f = ground_failures_.find(ground); f != ground_failures_.end()) {
          tv = withFailures(tv, f->second);
        }
        // Of two kind-level implications with this instance, the better evidenced.
        auto [f, inserted] = context.facts.try_emplace(ground, tv);
        if (!inserted) {
          if (!context.instantiations.count(ground) || f->second.count() >= tv.count()) return;
          f->second = tv;
        }
        Overlay::Instantiation why{k.atom, k.tv, {}, {}};
        for (std::size_t c : chosen) why.memberships.push_back(at[c].membership);
        constexpr std::size_t kShownInstances = 4;  // in proofs: enough to see where it came from
        why.instances.assign(k.instances.begin(),
                             k.instances.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                       k.instances.size(), kShownInstances)));
        context.instantiations[ground] = std::move(why);
        instantiated_from_[ground] = k.atom;
        ++made;
        return;
      }
      for (const auto& [i, wi] : candidates[v]) {
        if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
        chosen.push_back(i);
        self(self, v + 1, w * wi);
        chosen.pop_back();
      }
    };
    bind(bind, 0, 1.0);
  }
  return made;
}

std::size_t KindAbstraction::leaveOutAbsent(const AtomSpace& space,
                                            const std::vector<Handle>& at_hand,
                                            const std::string& action_predicate,
                                            Overlay& context) const {
  const Handle tries = space.findNode(AtomType::kPredicateNode, action_predicate);
  if (!tries) return 0;
  const std::unordered_set<Handle> here(at_hand.begin(), at_hand.end());
  std::size_t left_out = 0;
  for (const auto& name : kinds_) {
    const Handle kind = space.findNode(AtomType::kConceptNode, name);
    if (!kind) continue;
    for (Handle is : space.incoming(kind)) {
      if (space.type(is) != AtomType::kInheritanceLink) continue;
      const Handle x = space.outgoing(is, 0);
      if (space.outgoing(is, 1) != kind || here.count(x) || kindOf(space, x) != kind) continue;
      for (Handle e : space.incoming(x)) {
        if (space.type(e) != AtomType::kExecutionLink) continue;
        const Handle t = space.findLink(AtomType::kEvaluationLink, {tries, e});
        if (t && context.unavailable.insert(t).second) ++left_out;
      }
    }
  }
  return left_out;
}

const KindImplication* KindAbstraction::sourceOf(Handle ground) const {
  auto it = instantiated_from_.find(ground);
  if (it == instantiated_from_.end()) return nullptr;
  auto k = by_atom_.find(it->second);
  return k == by_atom_.end() ? nullptr : &implications_[k->second];
}

void KindAbstraction::disappointed(Handle ground) {
  auto it = instantiated_from_.find(ground);
  if (it == instantiated_from_.end()) return;
  failures_[it->second] += 1.0;
  ground_failures_[ground] += 1.0;
}

}  // namespace fetchworld::agent::pln
