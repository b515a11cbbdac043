<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="33" failures="1" skipped="0" time="665.020">
<testcase classname="nik22" name="nik22.n3.region.fixed-degree" time="0.475"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.298"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola.fixed-degree" time="10.088"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected.fixed-degree" time="0.327"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="1.952"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies.fixed-degree" time="10.102"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.427"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.633"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="20.283"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.a1.fixed-degree" time="10.045"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies.fixed-degree" time="10.145"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="10.044"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="10.070"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.454"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="10.088"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="65.431"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="92.947"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="36.096"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="164.915"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="245.314"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="41.638"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="51.539"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.311"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.392"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="42.586"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="54.038"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="1.152"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="87.529"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="10.123"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="130.197"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="19.018"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="81.705"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="108.303"><system-out>confirmed (exact-instances)</system-out></testcase>
</testsuite></testsuites>
