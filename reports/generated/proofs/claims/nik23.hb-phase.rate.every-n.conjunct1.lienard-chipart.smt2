; nik23.hb-phase.rate.every-n (conjunct 1), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.rate.every-n.conjunct1.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun r () Real)
(assert
 true)
(assert
 (let ((?x93 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x72 (- r 0.0)))
 (let ((?x76 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x72)))
 (let ((?x85 (* 1.0 ?x76)))
 (let (($x20 (and true true)))
 (let (($x56 (and $x20 true)))
 (let (($x57 (and $x20 $x56)))
 (let (($x66 (and true $x57)))
 (let (($x95 (and (and true (and (and (and $x57 $x66) (and $x66 $x57)) true)) (and (and $x57 true) (and $x66 true)))))
 (let (($x82 (and (and (and (and (and $x57 $x66) (and $x66 $x57)) true) true) (not (> ?x76 0.0)))))
 (let (($x110 (or (or $x82) (or (and $x95 (not (>= ?x85 ?x93)))) (or (and $x95 (not (>= ?x85 (- ?x93))))))))
 (let (($x30 (< 1.0 0.0)))
 (let (($x21 (> 1.0 0.0)))
 (let (($x34 (or (and $x21 (and (> (+ 0.0 r) 0.0) $x21)) (and $x30 (and (< (+ 0.0 r) 0.0) $x30)))))
 (let (($x44 (and (and $x20 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x34)))))
 (and (and (and $x20 $x21)) (and $x44 $x110))))))))))))))))))
(check-sat-using qfnra-nlsat)
