<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="39" failures="1" skipped="0" time="808.521">
<testcase classname="gk23" name="gk23.integral.fixed-degree" time="0.296"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.fixed-degree" time="0.276"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region.fixed-degree" time="0.495"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.392"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola.fixed-degree" time="10.091"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected.fixed-degree" time="0.426"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="2.152"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies.fixed-degree" time="10.105"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.440"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.638"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="20.100"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.a1.fixed-degree" time="10.046"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies.fixed-degree" time="10.147"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="10.047"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="10.070"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.453"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="10.089"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.every-n" time="0.281"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="88.972"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="113.327"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.rate.every-n" time="12.987"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="37.983"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="208.797"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="258.713"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="41.654"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="51.526"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.299"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.435"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="68.697"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="114.059"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="1.216"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="100.022"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="10.131"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.every-n" time="0.349"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="198.352"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="19.314"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="81.500"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.every-n" time="2.088"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="108.004"><system-out>confirmed (proved)</system-out></testcase>
</testsuite></testsuites>
