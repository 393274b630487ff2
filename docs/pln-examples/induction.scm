; InductionRule: b->a, b->c |- a->c. Inverted: sAB = sBA sB / sA = 0.6 * 0.2 / 0.3 = 0.4,
; cAB = 0.9 * 0.8 = 0.72. Deduction: sAC = 0.4 * 0.5 + 0.6 (0.4 - 0.2 * 0.5) / 0.8 = 0.425,
; cAC = 0.9 min(0.72, 0.8) = 0.648.
; target: (InheritanceLink (ConceptNode "a") (ConceptNode "c"))
; rules: axiom,induction
; expect: InductionRule 0.425 0.648
(ConceptNode "a" (stv 0.3 0.9))
(ConceptNode "b" (stv 0.2 0.9))
(ConceptNode "c" (stv 0.4 0.9))
(InheritanceLink (stv 0.6 0.8) (ConceptNode "b") (ConceptNode "a"))
(InheritanceLink (stv 0.5 0.8) (ConceptNode "b") (ConceptNode "c"))
