; nik23.hb-phase.monotone.fixed-degree (n = 2), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.hb-phase.monotone.fixed-degree.n2.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[1]| () Real)
(declare-fun |a[0]| () Real)
(declare-fun x () Real)
(assert
 (and (>= x 0.0) (<= x 65536.0) (>= |a[0]| (/ 1.0 64.0)) (<= |a[0]| 64.0) (>= |a[1]| (/ 1.0 64.0)) (<= |a[1]| 64.0)))
(assert
 (let (($x112 (> (+ (* (+ (* 0.0 x) 0.0) x) (- 0.0 (* (- 1.0) |a[1]|))) 0.0)))
 (let (($x23 (and true true)))
 (let (($x43 (and (and $x23 true) (and (and true $x23) (and true $x23)))))
 (let (($x75 (and true (and $x43 true))))
 (let (($x77 (and $x75 (and $x43 $x23))))
 (let (($x79 (and $x77 $x23)))
 (let (($x93 (and $x75 $x23)))
 (let (($x99 (and $x93 $x79)))
 (let (($x104 (and $x99 $x99)))
 (let (($x54 (< 1.0 0.0)))
 (let (($x58 (and (< (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0)) 0.0) (< (+ 0.0 (+ 0.0 |a[1]|)) 0.0) $x54 (< |a[1]| 0.0))))
 (let (($x48 (> 1.0 0.0)))
 (let (($x52 (and (> (+ 0.0 (+ (+ 0.0 |a[0]|) 0.0)) 0.0) (> (+ 0.0 (+ 0.0 |a[1]|)) 0.0) $x48 (> |a[1]| 0.0))))
 (let (($x63 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x48 $x52) (and $x54 $x58)))))
 (and (and (and $x43 (or (and (distinct 1.0 0.0) true))) (or $x63)) (and (and $x23 (> x 0.0))) (or (and (and (and $x104 true) true) (not $x112)))))))))))))))))))
(check-sat-using qfnra-nlsat)
