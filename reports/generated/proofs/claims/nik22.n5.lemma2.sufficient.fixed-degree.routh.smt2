; nik22.n5.lemma2.sufficient.fixed-degree, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik22.n5.lemma2.sufficient.fixed-degree.routh.smt2
; 
(set-info :status unknown)
(declare-fun y () Real)
(declare-fun x () Real)
(declare-fun a4 () Real)
(declare-fun a3 () Real)
(declare-fun a2 () Real)
(assert
 (and (>= a2 (/ 1.0 64.0)) (<= a2 64.0) (>= a3 (/ 1.0 64.0)) (<= a3 64.0) (>= a4 (/ 1.0 64.0)) (<= a4 64.0) (>= x 0.0) (<= x 65536.0) (>= y 0.0) (<= y 65536.0)))
(assert
 (let ((?x65 (- 0.0 0.0)))
 (let ((?x93 (- a3 0.0)))
 (let ((?x103 (+ (* (+ (* 0.0 y) (- 0.0 1.0)) y) ?x93)))
 (let ((?x99 (+ (* (+ (* (+ (* 0.0 x) (- 0.0 1.0)) x) ?x93) x) ?x65)))
 (let (($x26 (and true true)))
 (let (($x54 (and $x26 true)))
 (let (($x92 (and $x26 $x54)))
 (let (($x100 (and $x92 true)))
 (let ((?x66 (- a2 0.0)))
 (let ((?x78 (+ (* (+ (* 0.0 y) (- 0.0 a4)) y) ?x66)))
 (let ((?x73 (+ (* (+ (* (+ (* 0.0 x) (- 0.0 a4)) x) ?x66) x) ?x65)))
 (let (($x64 (and $x26 (and true $x54))))
 (let (($x74 (and $x64 true)))
 (let (($x113 (and (and (and (and $x74 $x74) (= ?x73 (+ (* ?x78 y) ?x65)))) (and (and (and $x100 $x100) (= ?x99 (+ (* ?x103 y) ?x65)))))))
 (let (($x34 (and (and (and (and true $x26) (and (distinct (* a3 a4) 0.0) true)) true) (< (/ a2 (* a3 a4)) 1.0))))
 (and (and $x34) (and (and $x26 (> x 0.0))) (and (and $x26 (> y 0.0))) (and (and $x26 (and (distinct x y) true))) $x113)))))))))))))))))
(check-sat-using qfnra-nlsat)
