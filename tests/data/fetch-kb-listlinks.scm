; The paper's fetch knowledge base (tests/data/fetch-kb.scm) as OpenCog users
; write it: every one-argument evaluation with its argument in a ListLink.
; The paper's fetch knowledge base (sections 5, 6.1 and 6.2), with the truth
; values of its inference trajectory: the mined implications <0.8, 0.01> and
; the Reward target it reached, <0.80, 0.0099>.

; Section 5: the try/can axiom.
(PredictiveImplicationLink (stv 1 0.9999)
  (SimultaneousAndLink
    (EvaluationLink (PredicateNode "try") (ListLink (VariableNode "$X")))
    (EvaluationLink (PredicateNode "can") (ListLink (VariableNode "$X"))))
  (EvaluationLink (PredicateNode "done") (ListLink (VariableNode "$X"))))
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (ListLink (VariableNode "$X")))
(EvaluationLink (stv 1 0.9999) (PredicateNode "can") (ListLink (VariableNode "$X")))

; Section 6.2: mined from perception.
(PredictiveImplicationLink (stv 1 0.01)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "done")
      (ListLink (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Ball"))))
    (EvaluationLink (PredicateNode "done")
      (ListLink (ExecutionLink (GroundedSchemaNode "lift") (ConceptNode "Ball")))))
  (EvaluationLink (PredicateNode "holding") (ListLink (ConceptNode "Ball"))))

; Section 6.1, stage 2 of the reward function, as the miner came to see it.
(PredictiveImplicationLink (stv 0.8 0.0099)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "holding") (ListLink (ConceptNode "Ball")))
    (EvaluationLink (PredicateNode "done")
      (ListLink (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Teacher"))))
    (EvaluationLink (PredicateNode "done")
      (ListLink (ExecutionLink (GroundedSchemaNode "drop") (ConceptNode "Ball")))))
  (EvaluationLink (PredicateNode "Reward")))
