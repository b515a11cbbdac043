; nik23.hb-phase.rate.every-n (conjunct 5), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.rate.every-n.conjunct5.routh.smt2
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
 (let ((?x83 (* (- (* qu ru) (* qv rv)) (+ (* qu rv) (* qv ru)))))
 (let ((?x74 (+ (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) X) (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) Y))))
 (let (($x20 (and true true)))
 (let (($x79 (and $x20 $x20)))
 (let (($x85 (and (and (and $x20 true) (and $x20 true)) (and $x79 $x79))))
 (let (($x100 (or (or (and $x85 (not (> ?x74 ?x83)))) (or (and $x85 (not (> ?x74 (- ?x83))))))))
 (let (($x58 (and $x20 true)))
 (let (($x60 (and $x58 (> (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) 0.0))))
 (let (($x65 (and (and (and (and true $x20) (> X (* qu qv)))) (and (and (and true $x20) (> X (- (* qu qv))))) (and (and (and true $x20) (>= Y (* ru rv)))) (and (and (and true $x20) (>= Y (- (* ru rv))))) (and $x60))))
 (and (and (and $x20 (> 1.0 0.0))) (and $x65 $x100))))))))))))
(check-sat-using qfnra-nlsat)
