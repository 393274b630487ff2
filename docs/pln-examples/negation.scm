; NOTRule: C from what is known of Not(C): s = 1 - 0.25, the same confidence.
; target: (PredicateNode "C")
; expect: NOTRule 0.75 0.7
(NotLink (stv 0.25 0.7) (PredicateNode "C"))
