; RevisionRule: a stored a->c <0.5, 0.5> (n1 = 800) revised with the deduced <0.8125, 0.72>
; (n2 = 800 * 0.72 / 0.28): s = (n1 0.5 + n2 0.8125) / (n1 + n2) = 0.725,
; c = (n1 + n2) / (n1 + n2 + 800) = 0.78125.
; target: (InheritanceLink (ConceptNode "a") (ConceptNode "c"))
; expect: RevisionRule 0.725 0.78125
(InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "b") (ConceptNode "c"))
(InheritanceLink (stv 0.5 0.5) (ConceptNode "a") (ConceptNode "c"))
