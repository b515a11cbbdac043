; nik23.stodola (n = 1), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.n1.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[0]| () Real)
(assert
 (and (>= |a[0]| (/ 1.0 16.0)) (<= |a[0]| 16.0)))
(assert
 (let (($x30 (< 1.0 0.0)))
 (let (($x31 (> 1.0 0.0)))
 (let (($x40 (or (and $x31 (and (> (+ 0.0 (+ 0.0 |a[0]|)) 0.0) $x31)) (and $x30 (and (< (+ 0.0 (+ 0.0 |a[0]|)) 0.0) $x30)))))
 (let (($x46 (and (and true (and (distinct 1.0 0.0) true)) (or (not true) (not $x40)))))
 (let (($x15 (and true true)))
 (let (($x22 (and $x15 (and true $x15))))
 (let (($x29 (and (and (and $x22 true) (> (+ 0.0 (+ 0.0 |a[0]|)) 0.0)))))
 (and (and $x29 (and (and (and $x22 true) $x31))) (and (and $x22 (or (and (distinct 1.0 0.0) true))) (or $x46)))))))))))
(check-sat-using qfnra-nlsat)
