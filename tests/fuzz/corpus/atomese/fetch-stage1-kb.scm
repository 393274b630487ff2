; What the agent knows during stage 1 of the paper's reward function
; (section 6.1): lifting the ball is rewarded. The Reward implication has the
; truth value of the paper's stage-1 plan, <0.83, 0.006>.
(PredictiveImplicationLink (stv 1 0.9999)
  (SimultaneousAndLink
    (EvaluationLink (PredicateNode "try") (VariableNode "$X"))
    (EvaluationLink (PredicateNode "can") (VariableNode "$X")))
  (EvaluationLink (PredicateNode "done") (VariableNode "$X")))
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
(EvaluationLink (stv 1 0.9999) (PredicateNode "can") (VariableNode "$X"))

(PredictiveImplicationLink (stv 1 0.01)
  (SequentialAndLink
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "goto") (ConceptNode "Ball")))
    (EvaluationLink (PredicateNode "done")
      (ExecutionLink (GroundedSchemaNode "lift") (ConceptNode "Ball"))))
  (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball")))

(PredictiveImplicationLink (stv 0.83 0.006)
  (EvaluationLink (PredicateNode "holding") (ConceptNode "Ball"))
  (EvaluationLink (PredicateNode "Reward")))
