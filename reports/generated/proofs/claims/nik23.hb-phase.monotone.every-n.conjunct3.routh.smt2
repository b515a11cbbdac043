; nik23.hb-phase.monotone.every-n (conjunct 3), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct3.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun dru () Real)
(declare-fun rv () Real)
(declare-fun drv () Real)
(declare-fun ru () Real)
(declare-fun qv () Real)
(declare-fun qu () Real)
(declare-fun dqu () Real)
(declare-fun dqv () Real)
(assert
 true)
(assert
 (let ((?x74 (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) (- (* ru drv) (* rv dru)))))
 (let ((?x64 (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) (- (* qu dqv) (* qv dqu)))))
 (let ((?x52 (- (- (+ (* dqu ru) (* qu dru)) (* dqv rv)) (* qv drv))))
 (let ((?x39 (+ (+ (+ (* dqu rv) (* qu drv)) (* dqv ru)) (* qv dru))))
 (let ((?x54 (- (* (- (* qu ru) (* qv rv)) ?x39) (* (+ (* qu rv) (* qv ru)) ?x52))))
 (let (($x24 (and true true)))
 (let (($x30 (and $x24 $x24)))
 (let (($x65 (and $x24 $x30)))
 (let (($x42 (and $x30 (and (and $x30 $x24) $x24))))
 (let (($x81 (and (and (and $x42 $x42) (and $x65 $x65)) (not (= ?x54 (+ ?x64 ?x74))))))
 (and (and (and $x24 (> 1.0 0.0))) (or $x81)))))))))))))
(check-sat-using qfnra-nlsat)
