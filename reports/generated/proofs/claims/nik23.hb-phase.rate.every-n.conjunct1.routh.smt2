; nik23.hb-phase.rate.every-n (conjunct 1), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.rate.every-n.conjunct1.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 true)
(assert
 (let ((?x112 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x91 (- r 0.0)))
 (let ((?x95 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x91)))
 (let ((?x104 (* 1.0 ?x95)))
 (let (($x20 (and true true)))
 (let (($x75 (and $x20 true)))
 (let (($x76 (and $x20 $x75)))
 (let (($x85 (and true $x76)))
 (let (($x114 (and (and true (and (and (and $x76 $x85) (and $x85 $x76)) true)) (and (and $x76 true) (and $x85 true)))))
 (let (($x101 (and (and (and (and (and $x76 $x85) (and $x85 $x76)) true) true) (not (> ?x95 0.0)))))
 (let (($x129 (or (or $x101) (or (and $x114 (not (>= ?x104 ?x112)))) (or (and $x114 (not (>= ?x104 (- ?x112))))))))
 (let (($x47 (and true (and (> (- 1.0) 0.0) (> (- (+ 0.0 r)) 0.0)))))
 (let (($x21 (> 1.0 0.0)))
 (let (($x51 (or (and $x21 (and true (and $x21 (> (+ 0.0 r) 0.0)))) (and (< 1.0 0.0) $x47))))
 (let (($x63 (and (and $x20 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x51)))))
 (and (and (and $x20 $x21)) (and $x63 $x129))))))))))))))))))
(check-sat-using qfnra-nlsat)
