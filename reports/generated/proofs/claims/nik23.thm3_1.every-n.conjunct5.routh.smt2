; nik23.thm3_1.every-n (conjunct 5), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, al -> lambda^1 al, b -> lambda^1 b, be -> lambda^2 be, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.conjunct5.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun g () Real)
(declare-fun ru () Real)
(declare-fun qv () Real)
(declare-fun rv () Real)
(declare-fun qu () Real)
(declare-fun Y () Real)
(declare-fun X () Real)
(assert
 (and (>= g 0.0) (<= g 1.0)))
(assert
 (let ((?x94 (* (- (* qu ru) (* qv rv)) (+ (* qu rv) (* qv ru)))))
 (let ((?x85 (+ (* (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) X) (* (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) Y))))
 (let (($x26 (and true true)))
 (let (($x90 (and $x26 $x26)))
 (let (($x96 (and (and (and $x26 true) (and $x26 true)) (and $x90 $x90))))
 (let (($x111 (or (or (and $x96 (not (> ?x85 ?x94)))) (or (and $x96 (not (> ?x85 (- ?x94))))))))
 (let (($x69 (and $x26 true)))
 (let (($x71 (and $x69 (> (+ (* (* 1.0 ru) ru) (* (* 1.0 rv) rv)) 0.0))))
 (let (($x76 (and (and (and (and true $x26) (> X (* qu qv)))) (and (and (and true $x26) (> X (- (* qu qv))))) (and (and (and true $x26) (>= Y (* ru rv)))) (and (and (and true $x26) (>= Y (- (* ru rv))))) (and $x71))))
 (and (and (and $x26 (< 0.0 g)) (and $x26 (< g 1.0))) (and (and $x26 (> 1.0 0.0))) (and $x76 $x111))))))))))))
(check-sat-using qfnra-nlsat)
