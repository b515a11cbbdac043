; nik23.thm3_1.every-n, scale-normalised: s -> lambda s: al -> lambda^1 al, be -> lambda^2 be, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, om -> lambda^1 om; om = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.thm3_1.every-n.lienard-chipart.smt2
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
 (let ((?x30 (- (* (* g al) 1.0))))
 (let ((?x58 (+ ?x30 (* al 1.0))))
 (let ((?x22 (- (* g be))))
 (let ((?x53 (+ ?x22 be)))
 (let ((?x65 (* ?x53 ?x58)))
 (let ((?x63 (* 1.0 (- (* ?x53 (+ dqv al)) (* ?x58 dqu)))))
 (let (($x15 (and true true)))
 (let (($x26 (and $x15 true)))
 (let (($x56 (and $x26 $x15)))
 (let (($x67 (and (and true (and $x56 (and $x56 true))) (and $x26 $x56))))
 (let (($x39 (and (and true (and $x26 (and $x26 true))) (and $x15 $x26))))
 (let (($x48 (and $x39 (> (* 1.0 (- (* ?x22 dqv) (* ?x30 dqu))) (- (* ?x22 ?x30))))))
 (let (($x41 (and $x39 (> (* 1.0 (- (* ?x22 dqv) (* ?x30 dqu))) (* ?x22 ?x30)))))
 (let (($x81 (and (and $x41) (and $x48) (and (and $x67 (> ?x63 ?x65))) (and (and $x67 (> ?x63 (- ?x65)))))))
 (and (and (and $x15 (< 0.0 g)) (and $x15 (< g 1.0))) (and (and $x15 (> 1.0 0.0))) $x81))))))))))))))))
(check-sat-using qfnra-nlsat)
