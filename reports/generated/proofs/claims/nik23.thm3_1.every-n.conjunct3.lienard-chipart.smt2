; nik23.thm3_1.every-n (conjunct 3), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, al -> lambda^1 al, b -> lambda^1 b, be -> lambda^2 be, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.conjunct3.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun g () Real)
(declare-fun dru () Real)
(declare-fun rv () Real)
(declare-fun drv () Real)
(declare-fun ru () Real)
(declare-fun qv () Real)
(declare-fun qu () Real)
(declare-fun dqu () Real)
(declare-fun dqv () Real)
(assert
 (and (>= g 0.0) (<= g 1.0)))
(assert
 (let ((?x81 (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) (- (* ru drv) (* rv dru)))))
 (let ((?x71 (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) (- (* qu dqv) (* qv dqu)))))
 (let ((?x59 (- (- (+ (* dqu ru) (* qu dru)) (* dqv rv)) (* qv drv))))
 (let ((?x46 (+ (+ (+ (* dqu rv) (* qu drv)) (* dqv ru)) (* qv dru))))
 (let ((?x61 (- (* (- (* qu ru) (* qv rv)) ?x46) (* (+ (* qu rv) (* qv ru)) ?x59))))
 (let (($x26 (and true true)))
 (let (($x37 (and $x26 $x26)))
 (let (($x72 (and $x26 $x37)))
 (let (($x49 (and $x37 (and (and $x37 $x26) $x26))))
 (let (($x88 (and (and (and $x49 $x49) (and $x72 $x72)) (not (= ?x61 (+ ?x71 ?x81))))))
 (and (and (and $x26 (< 0.0 g)) (and $x26 (< g 1.0))) (and (and $x26 (> 1.0 0.0))) (or $x88)))))))))))))
(check-sat-using qfnra-nlsat)
