; nik23.hb-phase.monotone.every-n (conjunct 6), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct6.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun dU0 () Real)
(declare-fun V0 () Real)
(declare-fun U0 () Real)
(declare-fun dV0 () Real)
(assert
 true)
(assert
 (let (($x73 (and (and (and (and true true) (and true true)) true) (not (> (- (* dV0 U0) (* V0 dU0)) 0.0)))))
 (let ((?x43 (- (* U0 (+ V0 (* (* 2.0 (* (* 1.0 1.0) 1.0)) dV0))) (* (* 1.0 V0) (* (* 2.0 1.0) dU0)))))
 (let ((?x45 (* 1.0 ?x43)))
 (let (($x44 (and (and true (and true (and (and true true) true))) (and (and true true) (and (and true true) true)))))
 (let (($x49 (and (and true $x44) (and true (and true true)))))
 (let (($x63 (and (and (and $x49 (> ?x45 (* U0 (* 1.0 V0))))) (and (and $x49 (> ?x45 (- (* U0 (* 1.0 V0)))))))))
 (and (and (and (and true true) (> 1.0 0.0))) (and $x63 (or $x73))))))))))
(check-sat-using qfnra-nlsat)
