; nik23.thm3_1.every-n (conjunct 1), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, al -> lambda^1 al, b -> lambda^1 b, be -> lambda^2 be, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.conjunct1.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun g () Real)
(declare-fun r () Real)
(assert
 (and (>= g 0.0) (<= g 1.0)))
(assert
 (let ((?x123 (* (+ (* 0.0 1.0) (+ 0.0 (+ 0.0 r))) (+ (* (+ (* 0.0 1.0) 1.0) 1.0) 0.0))))
 (let ((?x102 (- r 0.0)))
 (let ((?x106 (+ (* (+ (* 0.0 1.0) (- 0.0 0.0)) 1.0) ?x102)))
 (let ((?x115 (* 1.0 ?x106)))
 (let (($x26 (and true true)))
 (let (($x86 (and $x26 true)))
 (let (($x87 (and $x26 $x86)))
 (let (($x96 (and true $x87)))
 (let (($x125 (and (and true (and (and (and $x87 $x96) (and $x96 $x87)) true)) (and (and $x87 true) (and $x96 true)))))
 (let (($x112 (and (and (and (and (and $x87 $x96) (and $x96 $x87)) true) true) (not (> ?x106 0.0)))))
 (let (($x140 (or (or $x112) (or (and $x125 (not (>= ?x115 ?x123)))) (or (and $x125 (not (>= ?x115 (- ?x123))))))))
 (let (($x58 (and true (and (> (- 1.0) 0.0) (> (- (+ 0.0 r)) 0.0)))))
 (let (($x29 (> 1.0 0.0)))
 (let (($x62 (or (and $x29 (and true (and $x29 (> (+ 0.0 r) 0.0)))) (and (< 1.0 0.0) $x58))))
 (let (($x74 (and (and $x26 (or (and (distinct 1.0 0.0) true))) (or (and (and (and true (and (distinct 1.0 0.0) true)) true) $x62)))))
 (and (and (and $x26 (< 0.0 g)) (and $x26 (< g 1.0))) (and (and $x26 $x29)) (and $x74 $x140))))))))))))))))))
(check-sat-using qfnra-nlsat)
