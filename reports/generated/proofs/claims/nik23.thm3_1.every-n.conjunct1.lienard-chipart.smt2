; nik23.thm3_1.every-n (conjunct 1), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, al -> lambda^1 al, b -> lambda^1 b, be -> lambda^2 be, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.conjunct1.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun g () Real)
(declare-fun r () Real)
(assert
 (and (>= g 0.0) (<= g 1.0)))
(assert
 (let ((?x104 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x83 (- r 0.0)))
 (let ((?x87 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x83)))
 (let ((?x96 (* 1.0 ?x87)))
 (let (($x26 (and true true)))
 (let (($x67 (and $x26 true)))
 (let (($x68 (and $x26 $x67)))
 (let (($x77 (and true $x68)))
 (let (($x106 (and (and true (and (and (and $x68 $x77) (and $x77 $x68)) true)) (and (and $x68 true) (and $x77 true)))))
 (let (($x93 (and (and (and (and (and $x68 $x77) (and $x77 $x68)) true) true) (not (> ?x87 0.0)))))
 (let (($x121 (or (or $x93) (or (and $x106 (not (>= ?x96 ?x104)))) (or (and $x106 (not (>= ?x96 (- ?x104))))))))
 (let (($x41 (< 1.0 0.0)))
 (let (($x29 (> 1.0 0.0)))
 (let (($x45 (or (and $x29 (and (> (+ 0.0 r) 0.0) $x29)) (and $x41 (and (< (+ 0.0 r) 0.0) $x41)))))
 (let (($x55 (and (and $x26 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x45)))))
 (and (and (and $x26 (< 0.0 g)) (and $x26 (< g 1.0))) (and (and $x26 $x29)) (and $x55 $x121))))))))))))))))))
(check-sat-using qfnra-nlsat)
