; nik23.hb-phase.monotone.every-n (conjunct 1), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct1.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 true)
(assert
 (let ((?x97 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x76 (- r 0.0)))
 (let ((?x80 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x76)))
 (let ((?x89 (* 1.0 ?x80)))
 (let (($x24 (and true true)))
 (let (($x60 (and $x24 true)))
 (let (($x61 (and $x24 $x60)))
 (let (($x70 (and true $x61)))
 (let (($x99 (and (and true (and (and (and $x61 $x70) (and $x70 $x61)) true)) (and (and $x61 true) (and $x70 true)))))
 (let (($x86 (and (and (and (and (and $x61 $x70) (and $x70 $x61)) true) true) (not (> ?x80 0.0)))))
 (let (($x114 (or (or $x86) (or (and $x99 (not (>= ?x89 ?x97)))) (or (and $x99 (not (>= ?x89 (- ?x97))))))))
 (let (($x34 (< 1.0 0.0)))
 (let (($x25 (> 1.0 0.0)))
 (let (($x38 (or (and $x25 (and (> (+ 0.0 r) 0.0) $x25)) (and $x34 (and (< (+ 0.0 r) 0.0) $x34)))))
 (let (($x48 (and (and $x24 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x38)))))
 (and (and (and $x24 $x25)) (and $x48 $x114))))))))))))))))))
(check-sat-using qfnra-nlsat)
