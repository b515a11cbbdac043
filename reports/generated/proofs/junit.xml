<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="36" failures="1" skipped="0" time="673.231">
<testcase classname="gk23" name="gk23.integral.fixed-degree" time="0.304"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.fixed-degree" time="0.410"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region.fixed-degree" time="0.503"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.322"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola.fixed-degree" time="10.109"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected.fixed-degree" time="0.321"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="2.183"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies.fixed-degree" time="10.126"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.429"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.641"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="20.317"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.a1.fixed-degree" time="10.053"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies.fixed-degree" time="10.172"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="10.048"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="10.078"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.561"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="10.095"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="65.447"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="95.490"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="39.276"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="166.822"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="247.692"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="41.878"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="51.772"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.334"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.456"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="42.847"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="54.825"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="1.305"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="87.776"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="10.132"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="134.444"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="19.255"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="79.190"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.every-n" time="1.635"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="107.667"><system-out>confirmed (exact-instances)</system-out></testcase>
</testsuite></testsuites>
