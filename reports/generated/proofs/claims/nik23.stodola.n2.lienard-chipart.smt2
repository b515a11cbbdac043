; nik23.stodola (n = 2), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.n2.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[1]| () Real)
(declare-fun |a[0]| () Real)
(assert
 (and (>= |a[0]| (/ 1.0 16.0)) (<= |a[0]| 16.0) (>= |a[1]| (/ 1.0 16.0)) (<= |a[1]| 16.0)))
(assert
 (let (($x51 (< 1.0 0.0)))
 (let (($x62 (and (< (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0)) 0.0) (< (+ 0.0 (+ 0.0 |a[1]|)) 0.0) $x51 (< |a[1]| 0.0))))
 (let (($x55 (> 1.0 0.0)))
 (let ((?x41 (+ 0.0 (+ 0.0 |a[1]|))))
 (let (($x49 (> ?x41 0.0)))
 (let ((?x40 (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0))))
 (let (($x43 (> ?x40 0.0)))
 (let (($x64 (or (and $x55 (and $x43 $x49 $x55 (> |a[1]| 0.0))) (and $x51 $x62))))
 (let (($x70 (and (and true (and (distinct 1.0 0.0) true)) (or (not true) (not $x64)))))
 (let (($x19 (and true true)))
 (let (($x20 (and true $x19)))
 (let (($x39 (and (and $x19 true) (and $x20 $x20))))
 (let (($x61 (and (and (and (and $x39 true) $x43)) (and (and (and $x39 true) $x49)) (and (and (and $x39 true) $x55)))))
 (and $x61 (and (and $x39 (or (and (distinct 1.0 0.0) true))) (or $x70)))))))))))))))))
(check-sat-using qfnra-nlsat)
