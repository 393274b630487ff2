; A stored link is evidence for itself.
; target: (InheritanceLink (ConceptNode "a") (ConceptNode "b"))
; expect: axiom 0.9 0.8
(InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.9 0.8) (ConceptNode "b") (ConceptNode "c"))
