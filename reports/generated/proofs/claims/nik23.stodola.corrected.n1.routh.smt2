; nik23.stodola.corrected (n = 1), the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.corrected.n1.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 (and (>= r (/ 1.0 16.0)) (<= r 16.0)))
(assert
 (let (($x22 (and (and (and true true) (and true true)) true)))
 (let (($x56 (and $x22 true)))
 (let (($x43 (or (or (and $x56 (not (> r 0.0)))) (or (and $x56 (not (> 1.0 0.0)))))))
 (let (($x49 (and (< 1.0 0.0) (and true (and (> (- 1.0) 0.0) (> (- r) 0.0))))))
 (let (($x25 (> 1.0 0.0)))
 (let (($x55 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x25 (and true (and $x25 (> r 0.0)))) $x49))))
 (and (and (and $x22 (or (and (distinct 1.0 0.0) true))) (or $x55)) $x43))))))))
(check-sat-using qfnra-nlsat)
