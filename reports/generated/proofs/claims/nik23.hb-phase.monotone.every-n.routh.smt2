; nik23.hb-phase.monotone.every-n, scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, om -> lambda^1 om; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.routh.smt2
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
 (let (($x60 (and (and (and (and true true) (and true true)) true) (not (> (- (* dV0 U0) (* V0 dU0)) 0.0)))))
 (let ((?x30 (- (* U0 (+ V0 (* (* 2.0 (* (* 1.0 1.0) 1.0)) dV0))) (* (* 1.0 V0) (* (* 2.0 1.0) dU0)))))
 (let ((?x32 (* 1.0 ?x30)))
 (let (($x31 (and (and true (and true (and (and true true) true))) (and (and true true) (and (and true true) true)))))
 (let (($x36 (and (and true $x31) (and true (and true true)))))
 (let (($x50 (and (and (and $x36 (> ?x32 (* U0 (* 1.0 V0))))) (and (and $x36 (> ?x32 (- (* U0 (* 1.0 V0)))))))))
 (and (and (and (and true true) (> 1.0 0.0))) (and $x50 (or $x60))))))))))
(check-sat-using qfnra-nlsat)
