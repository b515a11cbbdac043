; gk23.radial.fixed-degree, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 gk23.radial.fixed-degree.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun domega () Real)
(declare-fun da () Real)
(declare-fun K () Real)
(assert
 (and (>= K (/ 1.0 10.0)) (<= K 1000.0) (>= da 0.0) (<= da (/ 1.0 10.0)) (>= domega 0.0) (<= domega 1.0)))
(assert
 (let (($x80 (not (= (/ (+ (* K da) domega) K) (+ (/ domega K) da)))))
 (let (($x71 (and (distinct K 0.0) true)))
 (let (($x77 (and (and (and (and (and true true) true) true) $x71) (and (and (and true true) $x71) true))))
 (let (($x44 (or (and (<= (- 1.0) 0.0)) (and (> (- 1.0) 0.0) (<= (- (+ 0.0 K)) 0.0)))))
 (let (($x32 (or (and (<= 1.0 0.0)) (and (> 1.0 0.0) (<= (+ 0.0 K) 0.0)))))
 (let (($x26 (> 1.0 0.0)))
 (let (($x54 (or (and $x26 (and true $x32)) (and (< 1.0 0.0) (and true $x44)))))
 (let (($x64 (or (and (and true (and (distinct 1.0 0.0) true)) (or (not true) $x54)))))
 (let (($x85 (or (and (and (and true true) (or (and (distinct 1.0 0.0) true))) $x64) (or (and $x77 $x80)))))
 (and (and (and (and true true) (> K 0.0))) $x85)))))))))))
(check-sat-using qfnra-nlsat)
