; nik23.stodola.corrected (n = 3), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.corrected.n3.lienard-chipart.smt2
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
 (let (($x63 (and (and (and true true) (and true true)) (and true $x38))))
 (let (($x88 (and $x63 true)))
 (let (($x113 (or (or (and $x88 (not (> (* |c[1]| r) 0.0)))) (or (and $x88 (not (> (+ (* |b[1]| r) |c[1]|) 0.0)))) (or (and $x88 (not (> (+ r |b[1]|) 0.0)))) (or (and $x88 (not (> 1.0 0.0)))))))
 (let ((?x61 (+ (* |b[1]| r) |c[1]|)))
 (let ((?x62 (+ r |b[1]|)))
 (let ((?x70 (* ?x62 ?x61)))
 (let (($x72 (> (+ ?x70 (* (- 1.0) (* |c[1]| r))) 0.0)))
 (let (($x78 (< 1.0 0.0)))
 (let (($x82 (and (< (* |c[1]| r) 0.0) (< ?x61 0.0) (< ?x62 0.0) $x78 $x72)))
 (let (($x66 (> 1.0 0.0)))
 (let (($x69 (> ?x62 0.0)))
 (let (($x68 (> ?x61 0.0)))
 (let ((?x59 (* |c[1]| r)))
 (let (($x67 (> ?x59 0.0)))
 (let (($x87 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x66 (and $x67 $x68 $x69 $x66 $x72)) (and $x78 $x82)))))
 (and (and (and $x63 (or (and (distinct 1.0 0.0) true))) (or $x87)) $x113))))))))))))))))))
(check-sat-using qfnra-nlsat)
