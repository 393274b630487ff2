; AbductionRule: a->b, c->b |- a->c. Inverted: sBC = sCB sC / sB = 0.5 * 0.2 / 0.4 = 0.25,
; cBC = 0.72. Deduction: sAC = 0.6 * 0.25 + 0.4 (0.2 - 0.4 * 0.25) / 0.6 = 0.2166667,
; cAC = 0.9 min(0.8, 0.72) = 0.648.
; target: (InheritanceLink (ConceptNode "a") (ConceptNode "c"))
; rules: axiom,abduction
; expect: AbductionRule 0.2166667 0.648
(ConceptNode "a" (stv 0.3 0.9))
(ConceptNode "b" (stv 0.4 0.9))
(ConceptNode "c" (stv 0.2 0.9))
(InheritanceLink (stv 0.6 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.5 0.8) (ConceptNode "c") (ConceptNode "b"))
