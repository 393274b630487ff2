; EvaluationImplicationRule: Evaluation(P, x), Imp(P, Q) |- Evaluation(Q, x), as
; member-deduction.scm: 0.75, 0.729.
; target: (EvaluationLink (PredicateNode "Q") (ConceptNode "x"))
; expect: EvaluationImplicationRule 0.75 0.729
(PredicateNode "P" (stv 0.4 0.9))
(PredicateNode "Q" (stv 0.5 0.9))
(EvaluationLink (stv 0.9 0.9) (PredicateNode "P") (ConceptNode "x"))
(ImplicationLink (stv 0.8 0.9) (PredicateNode "P") (PredicateNode "Q"))
