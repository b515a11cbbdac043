; nik23.thm3_1.every-n (conjunct 6), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, al -> lambda^1 al, b -> lambda^1 b, be -> lambda^2 be, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.conjunct6.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun g () Real)
(declare-fun al () Real)
(declare-fun be () Real)
(declare-fun dqu () Real)
(declare-fun dqv () Real)
(assert
 (and (>= g 0.0) (<= g 1.0)))
(assert
 (let ((?x41 (- (* (* g al) 1.0))))
 (let ((?x69 (+ ?x41 (* al 1.0))))
 (let ((?x33 (- (* g be))))
 (let ((?x64 (+ ?x33 be)))
 (let ((?x76 (* ?x64 ?x69)))
 (let ((?x74 (* 1.0 (- (* ?x64 (+ dqv al)) (* ?x69 dqu)))))
 (let (($x26 (and true true)))
 (let (($x37 (and $x26 true)))
 (let (($x67 (and $x37 $x26)))
 (let (($x78 (and (and true (and $x67 (and $x67 true))) (and $x37 $x67))))
 (let (($x50 (and (and true (and $x37 (and $x37 true))) (and $x26 $x37))))
 (let (($x59 (and $x50 (> (* 1.0 (- (* ?x33 dqv) (* ?x41 dqu))) (- (* ?x33 ?x41))))))
 (let (($x52 (and $x50 (> (* 1.0 (- (* ?x33 dqv) (* ?x41 dqu))) (* ?x33 ?x41)))))
 (let (($x92 (and (and $x52) (and $x59) (and (and $x78 (> ?x74 ?x76))) (and (and $x78 (> ?x74 (- ?x76)))))))
 (and (and (and $x26 (< 0.0 g)) (and $x26 (< g 1.0))) (and (and $x26 (> 1.0 0.0))) $x92))))))))))))))))
(check-sat-using qfnra-nlsat)
