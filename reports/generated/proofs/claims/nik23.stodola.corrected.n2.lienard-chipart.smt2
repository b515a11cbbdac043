; nik23.stodola.corrected (n = 2), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.corrected.n2.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |c[1]| () Real)
(declare-fun |b[1]| () Real)
(declare-fun r () Real)
(assert
 (and (>= r (/ 1.0 16.0)) (<= r 16.0) (>= |b[1]| (/ 1.0 16.0)) (<= |b[1]| 16.0) (>= |c[1]| (/ 1.0 16.0)) (<= |c[1]| 16.0)))
(assert
 (let (($x38 (and (and (and (and true true) true) (and true true)) true)))
 (let (($x24 (and true true)))
 (let (($x49 (and $x24 (and true $x38))))
 (let (($x66 (and $x49 true)))
 (let (($x86 (or (or (and $x66 (not (> |c[1]| 0.0)))) (or (and $x66 (not (> |b[1]| 0.0)))) (or (and $x66 (not (> 1.0 0.0)))))))
 (let (($x59 (< |b[1]| 0.0)))
 (let (($x57 (< 1.0 0.0)))
 (let (($x54 (> |b[1]| 0.0)))
 (let (($x52 (> 1.0 0.0)))
 (let (($x53 (> |c[1]| 0.0)))
 (let (($x62 (or (and $x52 (and $x53 $x54 $x52 $x54)) (and $x57 (and (< |c[1]| 0.0) $x59 $x57 $x59)))))
 (let (($x72 (and (and $x49 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x62)))))
 (and $x72 $x86))))))))))))))
(check-sat-using qfnra-nlsat)
