; The paper's fetch knowledge base (sections 5, 6.1 and 6.2), with the truth
; values of its inference trajectory: the mined implications <0.8, 0.01> and
; the Reward target it reached, <0.80, 0.0099>.

; Section 5: the try/can axiom.
(PredictiveImplicationLink (stv 1 0.9999)
  (SimultaneousAndLink
    (EvaluationLink (PredicateNode "try") (VariableNode "$X"))
    (EvaluationLink (PredicateNode "can") (VariableNode "$X")))
  (EvaluationLink (PredicateNode "done") (VariableNode "$X")))
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
(EvaluationLink (stv 1 0.9999) (PredicateNode "can") (VariableNode "$X"))

; Section 6.2: mined from perception.
(PredictiveImplicationLink (stv 1 0.01)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Ball")))
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "lift") (ConceptNode "Ball"))))
  (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball")))

; Section 6.1, stage 2 of the reward function, as the miner came to see it.
(PredictiveImplicationLink (stv 0.8 0.0099)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball"))
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Teacher")))
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "Ball"))))
  (EvaluationLink (PredicateNode "Reward")))
