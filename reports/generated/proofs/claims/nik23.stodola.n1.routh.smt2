; nik23.stodola (n = 1), the routh encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.n1.routh.smt2
(set-option :rlimit 15000000)
; 
(set-info :status unknown)
(declare-fun |a[0]| () Real)
(assert
 (and (>= |a[0]| (/ 1.0 16.0)) (<= |a[0]| 16.0)))
(assert
 (let (($x49 (and (> (- 1.0) 0.0) (<= (- (+ 0.0 (+ 0.0 |a[0]|))) 0.0))))
 (let (($x59 (and (< 1.0 0.0) (and true (or (and (<= (- 1.0) 0.0)) $x49)))))
 (let (($x38 (or (and (<= 1.0 0.0)) (and (> 1.0 0.0) (<= (+ 0.0 (+ 0.0 |a[0]|)) 0.0)))))
 (let (($x31 (> 1.0 0.0)))
 (let (($x65 (and (and true (and (distinct 1.0 0.0) true)) (or (not true) (or (and $x31 (and true $x38)) $x59)))))
 (let (($x15 (and true true)))
 (let (($x22 (and $x15 (and true $x15))))
 (let (($x29 (and (and (and $x22 true) (> (+ 0.0 (+ 0.0 |a[0]|)) 0.0)))))
 (and (and $x29 (and (and (and $x22 true) $x31))) (and (and $x22 (or (and (distinct 1.0 0.0) true))) (or $x65))))))))))))
(check-sat-using qfnra-nlsat)
