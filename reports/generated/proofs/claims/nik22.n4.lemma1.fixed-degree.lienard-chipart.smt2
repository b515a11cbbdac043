; nik22.n4.lemma1.fixed-degree, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik22.n4.lemma1.fixed-degree.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun y () Real)
(declare-fun x () Real)
(declare-fun a3 () Real)
(declare-fun a2 () Real)
(assert
 (and (>= a2 (/ 1.0 64.0)) (<= a2 64.0) (>= a3 (/ 1.0 64.0)) (<= a3 64.0) (>= x 0.0) (<= x 65536.0) (>= y 0.0) (<= y 65536.0)))
(assert
 (let (($x82 (= (+ (* (+ (* 0.0 x) a3) x) 0.0) (+ (* (+ (* 0.0 y) a3) y) 0.0))))
 (let (($x22 (and true true)))
 (let (($x42 (and $x22 true)))
 (let ((?x48 (- 0.0 0.0)))
 (let ((?x49 (- a2 0.0)))
 (let ((?x61 (+ (* (+ (* 0.0 y) (- 0.0 1.0)) y) ?x49)))
 (let ((?x56 (+ (* (+ (* (+ (* 0.0 x) (- 0.0 1.0)) x) ?x49) x) ?x48)))
 (let (($x66 (and (and (and (and $x22 $x42) true) (and (and $x22 $x42) true)) (= ?x56 (+ (* ?x61 y) ?x48)))))
 (and (and (and $x22 (> x 0.0))) (and (and $x22 (> y 0.0))) (and (and $x22 (and (distinct x y) true))) (and (and $x66) (and (and (and $x42 $x42) $x82)))))))))))))
(check-sat-using qfnra-nlsat)
