; nik23.stodola (n = 3), the lienard-chipart encoding of the negation: unsat is a proof.
; rerun without stabgeom: z3 nik23.stodola.n3.lienard-chipart.smt2
; 
(set-info :status unknown)
(declare-fun |a[2]| () Real)
(declare-fun |a[1]| () Real)
(declare-fun |a[0]| () Real)
(assert
 (and (>= |a[0]| (/ 1.0 16.0)) (<= |a[0]| 16.0) (>= |a[1]| (/ 1.0 16.0)) (<= |a[1]| 16.0) (>= |a[2]| (/ 1.0 16.0)) (<= |a[2]| 16.0)))
(assert
 (let (($x63 (> (+ (* |a[1]| |a[2]|) (* (- 1.0) |a[0]|)) 0.0)))
 (let (($x81 (< 1.0 0.0)))
 (let (($x86 (and (< (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0)) 0.0) (< (+ 0.0 (+ (+ 0.0 |a[1]|) 0.0)) 0.0) (< (+ 0.0 (+ 0.0 |a[2]|)) 0.0) $x81 $x63)))
 (let (($x76 (> 1.0 0.0)))
 (let ((?x56 (+ 0.0 (+ 0.0 |a[2]|))))
 (let (($x70 (> ?x56 0.0)))
 (let ((?x55 (+ 0.0 (+ (+ 0.0 |a[1]|) 0.0))))
 (let (($x64 (> ?x55 0.0)))
 (let ((?x54 (+ 0.0 (+ (+ (+ 0.0 |a[0]|) 0.0) 0.0))))
 (let (($x58 (> ?x54 0.0)))
 (let (($x89 (not (or (and $x76 (and $x58 $x64 $x70 $x76 $x63)) (and $x81 $x86)))))
 (let (($x99 (or (and (and true (and (distinct 1.0 0.0) true)) (or (not true) $x89)))))
 (let (($x22 (and true true)))
 (let (($x23 (and true $x22)))
 (let (($x33 (and $x23 $x23)))
 (let (($x53 (and (and (and $x22 true) true) (and $x33 (and true (and $x22 true))))))
 (let (($x82 (and (and (and (and $x53 true) $x58)) (and (and (and $x53 true) $x64)) (and (and (and $x53 true) $x70)) (and (and (and $x53 true) $x76)))))
 (and $x82 (and (and $x53 (or (and (distinct 1.0 0.0) true))) $x99))))))))))))))))))))
(check-sat-using qfnra-nlsat)
