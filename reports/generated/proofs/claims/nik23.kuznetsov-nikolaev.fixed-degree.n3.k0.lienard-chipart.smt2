; nik23.kuznetsov-nikolaev.fixed-degree (n = 3, k = 0), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k]; a[n - 1] = 1, the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.kuznetsov-nikolaev.fixed-degree.n3.k0.lienard-chipart.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[1]| () Real)
(declare-fun |a[0]| () Real)
(assert
 (and (> |a[0]| 0.0) (> |a[1]| 0.0)))
(assert
 (let ((?x45 (+ 0.0 (+ 0.0 1.0))))
 (let ((?x44 (+ 0.0 (+ (+ 0.0 |a[1]|) 0.0))))
 (let (($x72 (< (* (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 1.0) (* ?x44 ?x45))))
 (let (($x15 (and true true)))
 (let (($x16 (and true $x15)))
 (let (($x26 (and $x16 $x16)))
 (let (($x42 (and (and (and $x15 true) true) (and $x26 (and true (and $x15 true))))))
 (let (($x70 (and $x42 $x42)))
 (let (($x54 (> (+ |a[1]| (* (- 1.0) |a[0]|)) 0.0)))
 (let (($x60 (< 1.0 0.0)))
 (let (($x64 (and (< (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 0.0) (< ?x44 0.0) (< ?x45 0.0) $x60 $x54)))
 (let (($x48 (> 1.0 0.0)))
 (let (($x55 (and (> (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 0.0) (> ?x44 0.0) (> ?x45 0.0) $x48 $x54)))
 (let (($x69 (and (and (and true (and (distinct 1.0 0.0) true)) true) (or (and $x48 $x55) (and $x60 $x64)))))
 (and (and (and $x42 (or (and (distinct 1.0 0.0) true))) (or $x69)) (or (or (and (and $x70 $x70) (not $x72))))))))))))))))))))
(check-sat-using qfnra-nlsat)
