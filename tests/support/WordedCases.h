#pragma once
// Atomese text of implications learned under a word, for the tests of
// analogy: a lift of an object, and bringing it to the teacher.

#include <string>

namespace fetchworld::test {

inline std::string toldAtom(const std::string& word) {
  return "(EvaluationLink (PredicateNode \"Told\") (ConceptNode \"" + word + "\"))";
}

inline std::string nearMe(const std::string& object) {
  return "(EvaluationLink (PredicateNode \"near\") (ListLink (ConceptNode \"me\") (ConceptNode \"" +
         object + "\")))";
}

inline std::string tried(const std::string& action, const std::string& object) {
  return "(EvaluationLink (PredicateNode \"try\") (ExecutionLink (GroundedSchemaNode \"" + action +
         "\") (ConceptNode \"" + object + "\")))";
}

// SeqAnd(Told WORD, near(me, OBJECT), try lift OBJECT) => Reward, with the context in either order.
inline std::string liftUnder(const std::string& word, const std::string& object,
                             const std::string& stv = "0.9 0.1", bool near_first = false) {
  const std::string context =
      near_first ? nearMe(object) + toldAtom(word) : toldAtom(word) + nearMe(object);
  return "(PredictiveImplicationLink (stv " + stv + ") (SequentialAndLink " + context +
         tried("lift", object) + ") (EvaluationLink (PredicateNode \"Reward\")))\n";
}

// SeqAnd(Told WORD, holding OBJECT, near(me, person-1), try drop OBJECT) => Reward.
inline std::string bringUnder(const std::string& word, const std::string& object,
                              const std::string& stv = "1 0.1") {
  return "(PredictiveImplicationLink (stv " + stv + ") (SequentialAndLink " + toldAtom(word) +
         "(EvaluationLink (PredicateNode \"holding\") (ConceptNode \"" + object + "\"))" +
         nearMe("person-1") + tried("drop", object) +
         ") (EvaluationLink (PredicateNode \"Reward\")))\n";
}

}  // namespace fetchworld::test
