; MemberDeductionRule: Member(x, B), Inh(B, C) |- Member(x, C), deduction's strength with x
; at the default 0.2: 0.9 * 0.8 + 0.1 (0.5 - 0.4 * 0.8) / 0.6 = 0.75; confidence
; 0.9 * 0.9 * min(0.9, 0.9) = 0.729 (PLN book, ch. 10).
; target: (MemberLink (ConceptNode "x") (ConceptNode "C"))
; expect: MemberDeductionRule 0.75 0.729
(ConceptNode "B" (stv 0.4 0.9))
(ConceptNode "C" (stv 0.5 0.9))
(MemberLink (stv 0.9 0.9) (ConceptNode "x") (ConceptNode "B"))
(InheritanceLink (stv 0.8 0.9) (ConceptNode "B") (ConceptNode "C"))
