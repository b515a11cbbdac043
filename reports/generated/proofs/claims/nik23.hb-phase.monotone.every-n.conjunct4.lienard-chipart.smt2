; nik23.hb-phase.monotone.every-n (conjunct 4), scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.every-n.conjunct4.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun qv () Real)
(declare-fun qu () Real)
(declare-fun dqu () Real)
(declare-fun dqv () Real)
(assert
 true)
(assert
 (let (($x47 (not (> (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) 0.0))))
 (let (($x34 (and (and (and (and true true) (and true true)) true) (> (- (* qu dqv) (* qv dqu)) 0.0))))
 (and (and (and (and true true) (> 1.0 0.0))) (and (and $x34) (or (and (and (and true true) true) $x47)))))))
(check-sat-using qfnra-nlsat)
