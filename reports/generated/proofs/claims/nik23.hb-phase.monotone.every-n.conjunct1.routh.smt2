; nik23.hb-phase.monotone.every-n (conjunct 1), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct1.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 true)
(assert
 (let ((?x116 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x95 (- r 0.0)))
 (let ((?x99 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x95)))
 (let ((?x108 (* 1.0 ?x99)))
 (let (($x24 (and true true)))
 (let (($x79 (and $x24 true)))
 (let (($x80 (and $x24 $x79)))
 (let (($x89 (and true $x80)))
 (let (($x118 (and (and true (and (and (and $x80 $x89) (and $x89 $x80)) true)) (and (and $x80 true) (and $x89 true)))))
 (let (($x105 (and (and (and (and (and $x80 $x89) (and $x89 $x80)) true) true) (not (> ?x99 0.0)))))
 (let (($x133 (or (or $x105) (or (and $x118 (not (>= ?x108 ?x116)))) (or (and $x118 (not (>= ?x108 (- ?x116))))))))
 (let (($x51 (and true (and (> (- 1.0) 0.0) (> (- (+ 0.0 r)) 0.0)))))
 (let (($x25 (> 1.0 0.0)))
 (let (($x55 (or (and $x25 (and true (and $x25 (> (+ 0.0 r) 0.0)))) (and (< 1.0 0.0) $x51))))
 (let (($x67 (and (and $x24 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x55)))))
 (and (and (and $x24 $x25)) (and $x67 $x133))))))))))))))))))
(check-sat-using qfnra-nlsat)
