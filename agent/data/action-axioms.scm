; The action semantics of section 5 of the paper: if the agent tries X and can
; do X, then it has done X. Trying is always possible, and "can" is assumed for
; every action; the statistics of success are pushed into the mined
; implications instead.
(PredictiveImplicationLink (stv 1 0.9999)
  (SimultaneousAndLink
    (EvaluationLink (PredicateNode "try") (VariableNode "$X"))
    (EvaluationLink (PredicateNode "can") (VariableNode "$X")))
  (EvaluationLink (PredicateNode "done") (VariableNode "$X")))
(EvaluationLink (stv 1 0.9999) (PredicateNode "try") (VariableNode "$X"))
(EvaluationLink (stv 1 0.9999) (PredicateNode "can") (VariableNode "$X"))

; The body schema: going anywhere moves the body, whatever the place. The
; planner avoids an action on any object when what is avoided comes through
; the body's own motion (agent/control/Planner.h: findBodyAvoided).
(PredictiveImplicationLink (stv 1 0.9)
  (EvaluationLink (PredicateNode "try")
    (ExecutionLink (GroundedSchemaNode "goto") (VariableNode "$X")))
  (EvaluationLink (PredicateNode "walking") (ConceptNode "me")))
