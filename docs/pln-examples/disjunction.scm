; SimpleORRule: independent disjuncts, s = 1 - (1 - 0.5)(1 - 0.4) = 0.7, c = min(0.9, 0.8).
; target: (OrLink (PredicateNode "A") (PredicateNode "B"))
; expect: SimpleORRule 0.7 0.8
(PredicateNode "A" (stv 0.5 0.9))
(PredicateNode "B" (stv 0.4 0.8))
