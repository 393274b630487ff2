; Kind-level fetch knowledge as an OpenCog user writes it: for every ball
; $ball and person $person, holding the ball near the person and dropping it
; brings a reward. Forms: ImplicationScopeLink with a VariableList of
; TypedVariableLinks, InheritanceLink typing the variables, SetLink, AtTimeLink.
(ImplicationScopeLink (stv 0.9 0.05)
  (VariableList
    (TypedVariableLink (VariableNode "$ball") (TypeNode "ConceptNode"))
    (TypedVariableLink (VariableNode "$person") (TypeNode "ConceptNode")))
  (AndLink
    (InheritanceLink (VariableNode "$ball") (ConceptNode "ball"))
    (InheritanceLink (VariableNode "$person") (ConceptNode "person"))
    (SequentialAndLink
      (EvaluationLink (PredicateNode "holding") (VariableNode "$ball"))
      (EvaluationLink (PredicateNode "near") (ListLink (ConceptNode "me") (VariableNode "$person")))
      (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "drop") (VariableNode "$ball")))))
  (EvaluationLink (PredicateNode "Reward")))
(PredictiveImplicationScopeLink (stv 0.9 0.05)
  (TypedVariableLink (VariableNode "$person") (TypeNode "ConceptNode"))
  (TimeNode "1")
  (AndLink
    (InheritanceLink (VariableNode "$person") (ConceptNode "person"))
    (EvaluationLink (PredicateNode "try") (ExecutionLink (GroundedSchemaNode "goto") (VariableNode "$person"))))
  (EvaluationLink (PredicateNode "near") (ListLink (ConceptNode "me") (VariableNode "$person"))))
; The objects at hand, of their kinds; what the agent heard, and when; it holds the ball.
(InheritanceLink (stv 1 0.9) (ConceptNode "ball-7") (ConceptNode "ball"))
(InheritanceLink (stv 1 0.9) (ConceptNode "person-7") (ConceptNode "person"))
(MemberLink (stv 1 0.9) (ConceptNode "ball-7") (SetLink (ConceptNode "toys") (ConceptNode "red things")))
(AtTimeLink (stv 1 0.9) (TimeNode "12.5") (EvaluationLink (PredicateNode "heard") (ConceptNode "fetch")))
(EvaluationLink (stv 1 0.9) (PredicateNode "holding") (ConceptNode "ball-7"))
