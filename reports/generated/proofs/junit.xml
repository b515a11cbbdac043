<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="27" failures="1" skipped="0" time="696.441">
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.303"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="1.888"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.450"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.656"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="20.531"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="10.046"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="10.068"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.455"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="10.091"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="88.701"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="99.513"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="39.040"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="178.397"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="254.805"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="41.680"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="66.487"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.314"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.419"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="46.393"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="58.920"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="1.159"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="95.918"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="10.134"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="133.560"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="18.809"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="83.674"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="118.917"><system-out>confirmed (exact-instances)</system-out></testcase>
</testsuite></testsuites>
