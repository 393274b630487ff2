; InheritanceToSimilarityRule: |A & B| / |A or B| = 1 / (1/sAB + 1/sBA - 1)
; = 1 / (1/0.9 + 1/0.6 - 1) = 0.5625, c = min(0.8, 0.7).
; target: (SimilarityLink (ConceptNode "a") (ConceptNode "b"))
; expect: InheritanceToSimilarityRule 0.5625 0.7
(InheritanceLink (stv 0.9 0.8) (ConceptNode "a") (ConceptNode "b"))
(InheritanceLink (stv 0.6 0.7) (ConceptNode "b") (ConceptNode "a"))
