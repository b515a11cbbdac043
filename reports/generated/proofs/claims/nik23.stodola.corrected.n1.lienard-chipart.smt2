; nik23.stodola.corrected (n = 1), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.corrected.n1.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 (and (>= r (/ 1.0 16.0)) (<= r 16.0)))
(assert
 (let (($x22 (and (and (and true true) (and true true)) true)))
 (let (($x37 (and $x22 true)))
 (let (($x52 (or (or (and $x37 (not (> r 0.0)))) (or (and $x37 (not (> 1.0 0.0)))))))
 (let (($x33 (or (and (> 1.0 0.0) (and (> r 0.0) (> 1.0 0.0))) (and (< 1.0 0.0) (and (< r 0.0) (< 1.0 0.0))))))
 (let (($x43 (and (and $x22 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x33)))))
 (and $x43 $x52)))))))
(check-sat-using qfnra-nlsat)
