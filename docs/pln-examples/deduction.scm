; DeductionRule: a->b, b->c |- a->c, the term probabilities the default 0.2:
; sAC = sAB sBC + (1 - sAB)(sC - sB sBC)/(1 - sB) = 0.81 + 0.1 (0.2 - 0.18) / 0.8 = 0.8125,
; cAC = 0.9 min(cAB, cBC) = 0.72.
; target: (InheritanceLink (ConceptNode "a") (ConceptNode "c"))
; expect: DeductionRule 0.8125 0.72
(InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "b") (ConceptNode "c"))
