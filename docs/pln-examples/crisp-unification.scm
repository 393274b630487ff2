; CrispUnificationRule: a quantified fact, its variable bound, keeps its truth value.
; target: (EvaluationLink (PredicateNode "likes") (ListLink (ConceptNode "rex") (ConceptNode "ball")))
; expect: CrispUnificationRule 0.9 0.8
(EvaluationLink (stv 0.9 0.8) (PredicateNode "likes")
  (ListLink (VariableNode "$X") (ConceptNode "ball")))
