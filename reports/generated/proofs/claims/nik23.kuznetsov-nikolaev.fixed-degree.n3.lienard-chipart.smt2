; nik23.kuznetsov-nikolaev.fixed-degree (n = 3), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.kuznetsov-nikolaev.fixed-degree.n3.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[2]| () Real)
(declare-fun |a[1]| () Real)
(declare-fun |a[0]| () Real)
(assert
 (and (>= |a[0]| (/ 1.0 64.0)) (<= |a[0]| 64.0) (>= |a[1]| (/ 1.0 64.0)) (<= |a[1]| 64.0) (>= |a[2]| (/ 1.0 64.0)) (<= |a[2]| 64.0)))
(assert
 (let ((?x56 (+ 0.0 (+ 0.0 |a[2]|))))
 (let ((?x55 (+ 0.0 (+ (+ 0.0 |a[1]|) 0.0))))
 (let (($x84 (< (* (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 1.0) (* ?x55 ?x56))))
 (let (($x22 (and true true)))
 (let (($x23 (and true $x22)))
 (let (($x33 (and $x23 $x23)))
 (let (($x53 (and (and (and $x22 true) true) (and $x33 (and true (and $x22 true))))))
 (let (($x82 (and $x53 $x53)))
 (let (($x65 (> (+ (* |a[1]| |a[2]|) (* (- 1.0) |a[0]|)) 0.0)))
 (let (($x72 (< 1.0 0.0)))
 (let (($x76 (and (< (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 0.0) (< ?x55 0.0) (< ?x56 0.0) $x72 $x65)))
 (let (($x59 (> 1.0 0.0)))
 (let (($x66 (and (> (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 0.0) (> ?x55 0.0) (> ?x56 0.0) $x59 $x65)))
 (let (($x81 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x59 $x66) (and $x72 $x76)))))
 (and (and (and $x53 (or (and (distinct 1.0 0.0) true))) (or $x81)) (or (or (and (and $x82 $x82) (not $x84))))))))))))))))))))
(check-sat-using qfnra-nlsat)
