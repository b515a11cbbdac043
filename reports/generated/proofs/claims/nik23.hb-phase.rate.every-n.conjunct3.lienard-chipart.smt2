; nik23.hb-phase.rate.every-n (conjunct 3), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.rate.every-n.conjunct3.lienard-chipart.smt2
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
 (let ((?x70 (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) (- (* ru drv) (* rv dru)))))
 (let ((?x60 (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) (- (* qu dqv) (* qv dqu)))))
 (let ((?x48 (- (- (+ (* dqu ru) (* qu dru)) (* dqv rv)) (* qv drv))))
 (let ((?x35 (+ (+ (+ (* dqu rv) (* qu drv)) (* dqv ru)) (* qv dru))))
 (let ((?x50 (- (* (- (* qu ru) (* qv rv)) ?x35) (* (+ (* qu rv) (* qv ru)) ?x48))))
 (let (($x20 (and true true)))
 (let (($x26 (and $x20 $x20)))
 (let (($x61 (and $x20 $x26)))
 (let (($x38 (and $x26 (and (and $x26 $x20) $x20))))
 (let (($x77 (and (and (and $x38 $x38) (and $x61 $x61)) (not (= ?x50 (+ ?x60 ?x70))))))
 (and (and (and $x20 (> 1.0 0.0))) (or $x77)))))))))))))
(check-sat-using qfnra-nlsat)
