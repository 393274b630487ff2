; SimpleANDRule: independent conjuncts, s = 0.5 * 0.4, c = min(0.9, 0.8).
; target: (AndLink (PredicateNode "A") (PredicateNode "B"))
; expect: SimpleANDRule 0.2 0.8
(PredicateNode "A" (stv 0.5 0.9))
(PredicateNode "B" (stv 0.4 0.8))
