<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="39" failures="1" skipped="0" time="700.499">
<testcase classname="gk23" name="gk23.integral.fixed-degree" time="0.327"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.fixed-degree" time="0.327"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region.fixed-degree" time="0.479"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.303"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola.fixed-degree" time="10.089"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected.fixed-degree" time="0.319"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="2.088"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies.fixed-degree" time="10.104"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.430"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.643"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="20.196"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.a1.fixed-degree" time="10.052"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies.fixed-degree" time="10.137"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="10.051"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="10.074"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.477"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="10.084"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.every-n" time="0.394"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="65.764"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="93.958"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.rate.every-n" time="12.441"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="41.539"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="164.896"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="281.717"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="41.874"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="51.641"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.337"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.391"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="42.678"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="59.148"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="1.161"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="87.977"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="10.133"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.every-n" time="0.356"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="137.664"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="19.212"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="78.927"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.every-n" time="1.322"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="109.575"><system-out>confirmed (proved)</system-out></testcase>
</testsuite></testsuites>
