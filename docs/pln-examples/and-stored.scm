; An AndLink's own truth value answers for it (its parts say nothing here).
; target: (AndLink (PredicateNode "A") (PredicateNode "B"))
; expect: axiom 1 0.9
(AndLink (stv 1 0.9) (PredicateNode "A") (PredicateNode "B"))
