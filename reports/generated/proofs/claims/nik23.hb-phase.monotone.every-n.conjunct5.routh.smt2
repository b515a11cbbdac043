; nik23.hb-phase.monotone.every-n (conjunct 5), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct5.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun ru () Real)
(declare-fun qv () Real)
(declare-fun rv () Real)
(declare-fun qu () Real)
(declare-fun Y () Real)
(declare-fun X () Real)
(assert
 true)
(assert
 (let ((?x87 (* (- (* qu ru) (* qv rv)) (+ (* qu rv) (* qv ru)))))
 (let ((?x78 (+ (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) X) (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) Y))))
 (let (($x24 (and true true)))
 (let (($x83 (and $x24 $x24)))
 (let (($x89 (and (and (and $x24 true) (and $x24 true)) (and $x83 $x83))))
 (let (($x104 (or (or (and $x89 (not (> ?x78 ?x87)))) (or (and $x89 (not (> ?x78 (- ?x87))))))))
 (let (($x62 (and $x24 true)))
 (let (($x64 (and $x62 (> (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) 0.0))))
 (let (($x69 (and (and (and (and true $x24) (> X (* qu qv)))) (and (and (and true $x24) (> X (- (* qu qv))))) (and (and (and true $x24) (>= Y (* ru rv)))) (and (and (and true $x24) (>= Y (- (* ru rv))))) (and $x64))))
 (and (and (and $x24 (> 1.0 0.0))) (and $x69 $x104))))))))))))
(check-sat-using qfnra-nlsat)
