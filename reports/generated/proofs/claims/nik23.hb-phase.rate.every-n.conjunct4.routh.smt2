; nik23.hb-phase.rate.every-n (conjunct 4), scale-normalised: s -> lambda s: X -> lambda^2 X, Y -> lambda^2 Y, b -> lambda^1 b, c -> lambda^2 c, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, dru -> lambda^1 dru, drv -> lambda^1 drv, om -> lambda^1 om, qu -> lambda^1 qu, qv -> lambda^1 qv, r -> lambda^1 r, ru -> lambda^1 ru, rv -> lambda^1 rv; om = 1, the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.rate.every-n.conjunct4.routh.smt2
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
 (let (($x43 (not (> (+ (* (* 1.0 qu) qu) (* (* 1.0 qv) qv)) 0.0))))
 (let (($x30 (and (and (and (and true true) (and true true)) true) (> (- (* qu dqv) (* qv dqu)) 0.0))))
 (and (and (and (and true true) (> 1.0 0.0))) (and (and $x30) (or (and (and (and true true) true) $x43)))))))
(check-sat-using qfnra-nlsat)
