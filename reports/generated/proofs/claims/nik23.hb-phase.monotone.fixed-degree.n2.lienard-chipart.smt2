; nik23.hb-phase.monotone.fixed-degree (n = 2), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.fixed-degree.n2.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[0]| () Real)
(declare-fun x () Real)
(assert
 (and (>= x 0.0) (> |a[0]| 0.0)))
(assert
 (let (($x97 (not (> (+ (* (+ (* 0.0 x) 0.0) x) (- 0.0 (- 1.0))) 0.0))))
 (let (($x15 (and true true)))
 (let (($x31 (and (and $x15 true) (and (and true $x15) (and true $x15)))))
 (let (($x61 (and true (and $x31 true))))
 (let (($x63 (and $x61 (and $x31 $x15))))
 (let (($x64 (and $x63 $x15)))
 (let (($x77 (and $x61 $x15)))
 (let (($x82 (and $x77 $x64)))
 (let (($x87 (and $x82 $x82)))
 (let (($x41 (< 1.0 0.0)))
 (let (($x44 (and (< (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0)) 0.0) (< (+ 0.0 (+ 0.0 1.0)) 0.0) $x41 $x41)))
 (let (($x36 (> 1.0 0.0)))
 (let (($x39 (and (> (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0)) 0.0) (> (+ 0.0 (+ 0.0 1.0)) 0.0) $x36 $x36)))
 (let (($x49 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x36 $x39) (and $x41 $x44)))))
 (and (and (and $x31 (or (and (distinct 1.0 0.0) true))) (or $x49)) (and (and $x15 (> x 0.0))) (or (and (and (and $x87 true) true) $x97))))))))))))))))))
(check-sat-using qfnra-nlsat)
