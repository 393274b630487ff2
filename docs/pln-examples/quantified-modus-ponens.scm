; CrispUnificationRule, then ModusPonensRule: the implication for every $X, bound to rex:
; s = 0.9 * 0.8 + 0.2 * 0.2 = 0.76, c = min(0.9, 0.9).
; target: (EvaluationLink (PredicateNode "fetches") (ConceptNode "rex"))
; expect: ModusPonensRule 0.76 0.9
(EvaluationLink (stv 0.8 0.9) (PredicateNode "dog") (ConceptNode "rex"))
(ImplicationLink (stv 0.9 0.9)
  (EvaluationLink (PredicateNode "dog") (VariableNode "$X"))
  (EvaluationLink (PredicateNode "fetches") (VariableNode "$X")))
