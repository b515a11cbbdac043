; nik23.stodola.corrected (n = 2), the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.corrected.n2.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |c[1]| () Real)
(declare-fun |b[1]| () Real)
(declare-fun r () Real)
(declare-fun routh!1 () Real)
(declare-fun routh!0 () Real)
(assert
 (and (>= r (/ 1.0 16.0)) (<= r 16.0) (>= |b[1]| (/ 1.0 16.0)) (<= |b[1]| 16.0) (>= |c[1]| (/ 1.0 16.0)) (<= |c[1]| 16.0)))
(assert
 (let (($x38 (and (and (and (and true true) true) (and true true)) true)))
 (let (($x24 (and true true)))
 (let (($x49 (and $x24 (and true $x38))))
 (let (($x105 (and $x49 true)))
 (let (($x101 (or (or (and $x105 (not (> |c[1]| 0.0)))) (or (and $x105 (not (> |b[1]| 0.0)))) (or (and $x105 (not (> 1.0 0.0)))))))
 (let ((?x73 (- |b[1]|)))
 (let (($x82 (> ?x73 0.0)))
 (let (($x80 (= (* routh!1 ?x73) (- (* ?x73 (- |c[1]|)) (* (- 1.0) 0.0)))))
 (let (($x95 (and (and (=> $x82 $x80)) (and (> (- 1.0) 0.0) $x82 (> routh!1 0.0)))))
 (let (($x58 (> |b[1]| 0.0)))
 (let (($x60 (=> $x58 (= (* routh!0 |b[1]|) (- (* |b[1]| |c[1]|) (* 1.0 0.0))))))
 (let (($x57 (> 1.0 0.0)))
 (let (($x99 (or (and $x57 (and (and $x60) (and $x57 $x58 (> routh!0 0.0)))) (and (< 1.0 0.0) $x95))))
 (let (($x111 (and (and $x49 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x99)))))
 (and $x111 $x101))))))))))))))))
(check-sat-using qfnra-nlsat)
