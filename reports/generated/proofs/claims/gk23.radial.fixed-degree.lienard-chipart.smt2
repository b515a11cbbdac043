; gk23.radial.fixed-degree, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 gk23.radial.fixed-degree.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun domega () Real)
(declare-fun da () Real)
(declare-fun K () Real)
(assert
 (and (>= K (/ 1.0 10.0)) (<= K 1000.0) (>= da 0.0) (<= da (/ 1.0 10.0)) (>= domega 0.0) (<= domega 1.0)))
(assert
 (let (($x61 (not (= (/ (+ (* K da) domega) K) (+ (/ domega K) da)))))
 (let (($x52 (and (distinct K 0.0) true)))
 (let (($x58 (and (and (and (and (and true true) true) true) $x52) (and (and (and true true) $x52) true))))
 (let (($x30 (< 1.0 0.0)))
 (let (($x26 (> 1.0 0.0)))
 (let (($x34 (or (and $x26 (and (> (+ 0.0 K) 0.0) $x26)) (and $x30 (and (< (+ 0.0 K) 0.0) $x30)))))
 (let (($x40 (and (and true (and (distinct 1.0 0.0) true)) (or (not true) (not $x34)))))
 (let (($x46 (and (and (and true true) (or (and (distinct 1.0 0.0) true))) (or $x40))))
 (and (and (and (and true true) (> K 0.0))) (or $x46 (or (and $x58 $x61)))))))))))))
(check-sat-using qfnra-nlsat)
