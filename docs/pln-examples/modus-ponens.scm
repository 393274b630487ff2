; ModusPonensRule: sQ = sPQ sP + 0.2 (1 - sP) = 0.9 * 0.8 + 0.2 * 0.2 = 0.76, c = min(0.9, 0.9).
; target: (PredicateNode "Q")
; expect: ModusPonensRule 0.76 0.9
(PredicateNode "P" (stv 0.8 0.9))
(ImplicationLink (stv 0.9 0.9) (PredicateNode "P") (PredicateNode "Q"))
