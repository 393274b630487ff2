; InversionRule (Bayes' rule): sBA = sAB sA / sB = 0.6 * 0.2 / 0.4 = 0.3, cBA = 0.9 cAB = 0.81.
; target: (InheritanceLink (ConceptNode "b") (ConceptNode "a"))
; expect: InversionRule 0.3 0.81
(ConceptNode "a" (stv 0.2 0.9))
(ConceptNode "b" (stv 0.4 0.9))
(InheritanceLink (stv 0.6 0.9) (ConceptNode "a") (ConceptNode "b"))
