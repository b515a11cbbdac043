<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="51" failures="12" skipped="1" time="44.483">
<testcase classname="nik22" name="nik22.bounded" time="0.009"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.lemma3" time="1.139"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region" time="0.005"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1" time="0.009"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola" time="0.004"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature" time="0.000"><failure message="refuted">a printed formula differs from the exact value
re-check: stabgeom check nik22.n5.a2a1.curvature --params a2=1/7,a3=1,x=1/10,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected" time="0.004"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected" time="0.544"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.necessary" time="0.548"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.sufficient" time="0.013"><failure message="refuted">a0 = 1/16, bound a3^2 a4 / (4 a5^2) = 1/16: the (a1, a2) region is empty (exact)
re-check: stabgeom check nik22.n5.a2a1.existence.sufficient --params a3=1/2,r=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies" time="0.324"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected" time="0.018"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.necessary" time="0.001"><failure message="refuted">mu2 = 3; the D-curve (x &gt; 0) has 0 double point(s) (exact, CGAL's algebraic kernel)
re-check: stabgeom check nik22.n5.lemma2.necessary --params a2=3,a3=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient" time="0.017"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="0.005"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.A" time="1.358"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.A1" time="1.885"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.B" time="0.000"><skipped message="inconclusive">the conclusion was decided at none of the points drawn: the a2 coordinates of B, B1 and the ray OB are not in the text</skipped></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.corrected" time="0.154"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies" time="0.151"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.necessary" time="0.003"><failure message="refuted">mu2 = 2/27, mu3 = 18, mu2 + mu3 = 488/27; the D-curve (x &gt; 0) has 0 double point(s) (exact)
re-check: stabgeom check nik22.n6.lemma2.necessary --params a2=1/3,a3=9,a4=1/2,a5=1,a6=1</failure></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient" time="0.160"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.sup-point" time="0.021"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary" time="3.197"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient" time="3.288"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary" time="5.706"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.sufficient" time="0.237"><failure message="refuted">a0 = 0, a1 = 0, a2 = 113/6, a3 = 1547/72, a4 = 183/16, a5 = 5/3, a6 = 1: the (a0, a1) region is empty (exact), P̂ = 113/6 + 1547/72*s + 183/8*s^2 + 10/3*s^3 + 3*s^4 is stable
re-check: stabgeom check nik23.example3.sufficient --params n=6,r=1/3,b1=1/3,c1=1/4,b2=1,c2=1,b3=2,c3=11,d2=1,d3=7/6,d4=3/4,d5=1/2</failure></testcase>
<testcase classname="nik23" name="nik23.free-coefficient" time="0.022"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone" time="0.894"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range" time="0.006"><failure message="refuted">a0 = 1/40, a1 = 331/600, a2 = 669/200, a3 = 1021/300, a4 = 13/10, a5 = 1: U has 2 of 2 roots positive, V 2 of 2; interlacing yes; arg(U + jV) increasing on (0, inf); 4 axis crossing(s), so beyond the last root the argument lies in (4 pi/2, 5 pi/2)
re-check: stabgeom check nik23.hb-phase.range --params n=5,r=1/10,b1=1,c1=1/12,b2=1/5,c2=3,b3=1,c3=1/8,b4=1,c4=1/9,b5=1,c5=1</failure></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected" time="0.634"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary" time="0.186"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.sufficient" time="0.056"><failure message="refuted">a0 = 0, a1 = 0, a2 = 358819/6, a3 = 89414/3, a4 = 31913/3, a5 = 37145/9, a6 = 18323/24, a7 = 832/3, a8 = 113/2, a9 = 1: P̂ is not stable; V̂'Û - V̂Û' = 3792482137/27 - 74030515/2*x + 745006387/36*x^2 - 32047256/9*x^3 + 357741/2*x^4 &gt; 0 on [0, inf)
re-check: stabgeom check nik23.ineq3_8.sufficient --params n=9,r=1/4,b1=2,c1=13,b2=9,c2=13,b3=2,c3=9,b4=15,c4=1/3,d2=2,d3=1,d4=2/3,d5=2/3,d6=1/2,d7=1,d8=2</failure></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="0.016"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11" time="0.235"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary" time="8.428"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.sufficient" time="0.665"><failure message="refuted">a0 = 0, a1 = 0, a2 = 2425/112, a3 = 2003/60, a4 = 3359/70, a5 = 264/25, a6 = 151/14, a7 = 1: the (a0, a1) region is empty (exact), P̂ = 2425/112 + 2003/60*s + 3359/35*s^2 + 528/25*s^3 + 453/14*s^4 + 3*s^5 is stable
re-check: stabgeom check nik23.lemma3_2.sufficient --params n=7,r=1/4,b1=1,c1=1/10,b2=4,c2=10,b3=1/7,c3=3/2,b4=1,c4=1/3,d2=1,d3=7/6,d4=2,d5=3/5,d6=2,d7=1,d8=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2a.disconnected" time="0.036"><failure message="refuted">1 component(s) (exact); a1crit = 0; stable points right of it
re-check: stabgeom check nik23.sec2a.disconnected --params a3=5,A0=5,A1=5,A2=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex" time="1.216"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp" time="0.004"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2" time="0.000"><failure message="refuted">the D-curve meets a0 = 0 at a1 ~ 0.187500 at x ~ 0.750000
re-check: stabgeom check nik23.sec2b.nonconvex.p2 --params a3=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected" time="0.029"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6" time="0.615"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7" time="4.488"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="0.000"><failure message="refuted">n = 5, P = 13 + 14*s + 5*s^2 + s^3 + 1/11*s^4 + s^5 is not stable (exact Routh-Hurwitz)
re-check: stabgeom check nik23.stodola --params n=5,a0=13,a1=14,a2=5,a3=1,a4=1/11,a5=1,a6=6,a7=1/3</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="0.008"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1" time="5.273"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected" time="0.616"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary" time="0.703"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.sufficient" time="0.001"><failure message="refuted">a0 = 13, a1 = -5, a2 = 1: U has 1 of 1 roots positive, V 0 of 0; interlacing yes; arg(U + jV) not increasing on (0, inf); P is not stable
re-check: stabgeom check nik23.thm3_3.hb.sufficient --params n=2,r=1/2,b1=5,c1=13,b2=3,c2=1,b3=2,c3=1/11,b4=1/3,c4=9,flip=1</failure></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase" time="1.549"><system-out>confirmed (exact-instances)</system-out></testcase>
</testsuite></testsuites>
