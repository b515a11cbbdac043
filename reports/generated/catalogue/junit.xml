<?xml version="1.0" encoding="UTF-8"?>
<testsuites><testsuite name="stabgeom" tests="109" failures="24" skipped="1" time="96.350">
<testcase classname="gk23" name="gk23.integral" time="0.001"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.integral.fixed-degree" time="0.015"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.integral.response" time="0.002"><failure message="refuted">Kc = 1.562e-07 1/m, omega0 = 0.00123786 1/s (period 84.6 min); ODE against (12): 4.3e-12, against (13) as printed: 6.4e+06, against domega/omega0 sin omega0 t: 7.3e-12 (largest deviation over two periods / the formula's amplitude); drift amplitude 13.47 deg
re-check: stabgeom check gk23.integral.response --params k=1,dA=1/7,domega=1/3437,Kd=0</failure></testcase>
<testcase classname="gk23" name="gk23.integral.response.corrected" time="0.047"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.integral.schuler" time="0.000"><failure message="refuted">T^2 in [7156.761332, 7156.761332] min^2, T = 84.5976 min (84.4 needs T^2 in [7114.9225, 7131.8025])
re-check: stabgeom check gk23.integral.schuler --params R=6400000,g=196133/20000</failure></testcase>
<testcase classname="gk23" name="gk23.integral.schuler.mean-radius" time="0.000"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial" time="0.002"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.fixed-degree" time="0.005"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.oscillation" time="0.000"><failure message="refuted">(4) = p + 176 pi/180 has the single real root -3.07178 1/s: no oscillation, no overshoot; the ODE from e(0) = 1 over 5 T is monotone and positive (min 0.00674)
re-check: stabgeom check gk23.radial.oscillation --params K=176</failure></testcase>
<testcase classname="gk23" name="gk23.radial.static-error" time="0.000"><failure message="refuted">(6) = domega/K + da/g = 1/75 rad = [0.7639437, 0.7639437] deg (0.7643 with 57.325); drift share 1/4
re-check: stabgeom check gk23.radial.static-error --params K=30,domega=1/10,da=1/100</failure></testcase>
<testcase classname="gk23" name="gk23.radial.static-error.rounded" time="0.000"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="gk23" name="gk23.radial.time-constant" time="0.000"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.bounded" time="0.010"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik22" name="nik22.lemma3" time="0.737"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region" time="0.003"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n3.region.fixed-degree" time="0.029"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1" time="0.008"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.lemma1.fixed-degree" time="0.007"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola" time="0.005"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n4.parabola.fixed-degree" time="0.046"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature" time="0.000"><failure message="refuted">a printed formula differs from the exact value
re-check: stabgeom check nik22.n5.a2a1.curvature --params a2=1/7,a3=1,x=1/10,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected" time="0.004"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.curvature.corrected.fixed-degree" time="0.016"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected" time="0.324"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.corrected.fixed-degree" time="1.239"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.necessary" time="0.341"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.existence.sufficient" time="0.013"><failure message="refuted">a0 = 1/16, bound a3^2 a4 / (4 a5^2) = 1/16: the (a1, a2) region is empty (exact)
re-check: stabgeom check nik22.n5.a2a1.existence.sufficient --params a3=1/2,r=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies" time="0.323"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.a2a1.frequencies.fixed-degree" time="0.049"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected" time="0.017"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.corrected.fixed-degree" time="0.019"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.necessary" time="0.003"><failure message="refuted">mu2 = 3; the D-curve (x &gt; 0) has 0 double point(s) (exact, CGAL's algebraic kernel)
re-check: stabgeom check nik22.n5.lemma2.necessary --params a2=3,a3=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient" time="0.016"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.lemma2.sufficient.fixed-degree" time="0.008"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n5.mu2" time="0.008"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.A" time="0.864"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.A1" time="1.065"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.B" time="0.000"><skipped message="inconclusive">the conclusion was decided at none of the 200 points drawn: the a2 coordinates of B, B1 and the ray OB are not in the text</skipped></testcase>
<testcase classname="nik22" name="nik22.n6.control-points.a1.fixed-degree" time="0.017"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.corrected" time="0.148"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies" time="0.146"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.frequencies.fixed-degree" time="0.071"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.necessary" time="0.008"><failure message="refuted">mu2 = 2/27, mu3 = 18, mu2 + mu3 = 488/27; the D-curve (x &gt; 0) has 0 double point(s) (exact)
re-check: stabgeom check nik22.n6.lemma2.necessary --params a2=1/3,a3=9,a4=1/2,a5=1,a6=1</failure></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient" time="0.155"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.n6.lemma2.sufficient.fixed-degree" time="0.015"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation" time="0.051"><failure message="refuted">T_omega = 13.333 s, C2 = 13.533, C3 = 2.6767, C4 = 0.13333, omega = 2.2247, k_gamma = 21.807, k_omega_x = 46.403; P = a0 = 39936548498/1248984375, a1 = 167861663729/2431356250, a2 = 203/15, a3 = 803/300, a4 = 2/15: stable, outside the sector (oscillation degree 2.6108 against mu = 433/250); with (4.8)'s 0.4 -&gt; 0.14: stable, in the sector (oscillation 1.731)
re-check: stabgeom check nik22.roll.adaptation --params M=1/2,h=1,jx=1,T1=1/10,T2=1/10,mu=433/250</failure></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation.corrected" time="0.091"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation.example" time="0.047"><failure message="refuted">T_omega = 4.9939 s, C2 = 5.2194, C3 = 1.1359, C4 = 0.04896, omega = 2.0218, k_gamma = 4.2803, k_omega_x = 9.3925; P = a0 = 8359016648589350452267867/820673084017081331250000, a1 = 6402073114152068790388525847/274173336264220590928659375, a2 = 3070241/588234, a3 = 668167/588234, a4 = 4800/98039: stable, outside the sector (oscillation degree 2.2654 against mu = 433/250); with (4.8)'s 0.4 -&gt; 0.14: stable, in the sector (oscillation 1.731)
re-check: stabgeom check nik22.roll.adaptation.example --params M=79/100,h=5/6,jx=1,T1=1/6,T2=1/17,mu=433/250</failure></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation.physical" time="0.221"><failure message="refuted">T_omega = 0.6 s, C2 = 0.78333, C3 = 0.11833, C4 = 0.005, omega = 2.9127, k_gamma = 1.3956, k_omega_x = 1.1326; P = a0 = 78402976741070259583779721401/12361792250000000000000000000, a1 = 4599575516153284023429197511599/748228380411875000000000000000, a2 = 52111289502302428669450990395716893681549855493/66061579103467792742459947613001238262999211780, a3 = 4300279905015762694283908852786369264831814599/36033588601891523314069062334364311779817751880, a4 = 50000000000000000000000000000000000000000000/9909236865520168911368992141950185739449881767: stable, outside the sector (oscillation degree 3.7509 against mu = 433/250); with (4.8)'s 0.4 -&gt; 0.14: stable, outside the sector (oscillation 3.751); with T_omega from (3.6) instead of Y (3.8): stable, outside the sector (oscillation 3.767); with B0 = 6.82 (gains halved): stable, in the sector (oscillation 1.716); with all three: stable, in the sector (oscillation 1.723)
re-check: stabgeom check nik22.roll.adaptation.physical --params M=2/3,h=0,jx=1,T1=1/12,T2=1/10,mu=433/250</failure></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation.physical.corrected" time="0.342"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.adaptation.physical.example" time="0.208"><failure message="refuted">T_omega = 4.9939 s, C2 = 5.2143, C3 = 1.1048, C4 = 0.020383, omega = 2.0767, k_gamma = 4.5115, k_omega_x = 10.689; P = a0 = 213598330847403565784904733470693246272416167/9987713552283946108507226562500000000000000, a1 = 2321936322541159170921051581505957607266841081671689/44938267337631215847622790306262500000000000000000, a2 = 789716381718401054808589397669290149802569281733346/407046546685338119038970415351409012993138407864255, a3 = 40430737086439511237078275571800432817982157045359/105530586177680253084177515091106040405628476112955, a4 = 4000000000000000000000000000000000000000000000000/569865165359473366654558581491972618190393771009957: stable, outside the sector (oscillation degree 10.72 against mu = 433/250); with (4.8)'s 0.4 -&gt; 0.14: stable, outside the sector (oscillation 7.494); with T_omega from (3.6) instead of Y (3.8): stable, outside the sector (oscillation 3.561); with B0 = 6.82 (gains halved): stable, outside the sector (oscillation 4.62); with all three: stable, in the sector (oscillation 1.718)
re-check: stabgeom check nik22.roll.adaptation.physical.example --params M=79/100,h=5/6,jx=1,T1=1/49,T2=1/5,mu=433/250</failure></testcase>
<testcase classname="nik22" name="nik22.roll.approximations" time="0.001"><failure message="refuted">h = 1/10: Y = 0.8313, x_rho (1 - 0.1363 h) = 0.878014, relative error 5.32 % (T_omega (3.10) is off by the factor 1.05619 against (3.6)); least squares at 1-km steps (floating, for identification): rho / 1.225 ~ 0.9957 -1.0912 h +0.3567 h^2; a / 340.3 ~ 1.0001 -0.1405 h; x_rho (1 - 0.8522 h) ~ 0.9841 -1.7645 h +0.8307 h^2; x_rho (1 - 0.1363 h) ~ 0.9938 -1.1989 h +0.4325 h^2
re-check: stabgeom check nik22.roll.approximations --params h=1/10,tol=1/100</failure></testcase>
<testcase classname="nik22" name="nik22.roll.approximations.product" time="0.001"><failure message="refuted">h = 1/5: Y = 0.667004, (3.7) = 0.656786, relative error 1.556 % (T_omega (3.10) is off by the factor 0.984681 against (3.6)); least squares at 1-km steps (floating, for identification): rho / 1.225 ~ 0.9957 -1.0912 h +0.3567 h^2; a / 340.3 ~ 1.0001 -0.1405 h; x_rho (1 - 0.8522 h) ~ 0.9841 -1.7645 h +0.8307 h^2; x_rho (1 - 0.1363 h) ~ 0.9938 -1.1989 h +0.4325 h^2
re-check: stabgeom check nik22.roll.approximations.product --params h=1/5,tol=1/100</failure></testcase>
<testcase classname="nik22" name="nik22.roll.atmosphere" time="0.022"><failure message="refuted">H = 12000 m: (2.4) = 0.31997, standard atmosphere 0.311938 (T = 216.65 K), relative error 2.575 %; least squares at 1-km steps (floating, for identification): rho / 1.225 ~ 0.9957 -1.0912 h +0.3567 h^2; a / 340.3 ~ 1.0001 -0.1405 h; x_rho (1 - 0.8522 h) ~ 0.9841 -1.7645 h +0.8307 h^2; x_rho (1 - 0.1363 h) ~ 0.9938 -1.1989 h +0.4325 h^2
re-check: stabgeom check nik22.roll.atmosphere --params H=12000,tol=1/100</failure></testcase>
<testcase classname="nik22" name="nik22.roll.atmosphere.sound" time="0.034"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.coefficients" time="0.010"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.example-constants" time="0.000"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik22" name="nik22.roll.example-constants.b0-from-1.9" time="0.000"><failure message="refuted">B0 from (1.9) and (3.3) = 2 x 340.3 / l x m_delta / m_omega = 6.8171; (3.13) gives 3.40855, half of it
re-check: stabgeom check nik22.roll.example-constants.b0-from-1.9 --params Jxmax=20000000,S=350,l=577/10,m_omega=51/125,m_delta=1179/5000</failure></testcase>
<testcase classname="nik22" name="nik22.sup-point" time="0.019"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary" time="2.741"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.necessary.fixed-degree" time="0.034"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient" time="2.876"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example2.sufficient.fixed-degree" time="0.151"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary" time="4.298"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.necessary.fixed-degree" time="0.036"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.example3.sufficient" time="3.547"><failure message="refuted">a0 = 0, a1 = 0, a2 = 113/6, a3 = 1547/72, a4 = 183/16, a5 = 5/3, a6 = 1: the (a0, a1) region is empty (exact), P̂ = 113/6 + 1547/72*s + 183/8*s^2 + 10/3*s^3 + 3*s^4 is stable
re-check: stabgeom check nik23.example3.sufficient --params n=6,r=1/3,b1=1/3,c1=1/4,b2=1,c2=1,b3=2,c3=11,d2=1,d3=7/6,d4=3/4,d5=1/2</failure></testcase>
<testcase classname="nik23" name="nik23.free-coefficient" time="0.021"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone" time="0.542"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.every-n" time="0.011"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.monotone.fixed-degree" time="0.480"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range" time="0.006"><failure message="refuted">a0 = 1/40, a1 = 331/600, a2 = 669/200, a3 = 1021/300, a4 = 13/10, a5 = 1: U has 2 of 2 roots positive, V 2 of 2; interlacing yes; arg(U + jV) increasing on (0, inf); 4 axis crossing(s), so beyond the last root the argument lies in (4 pi/2, 5 pi/2)
re-check: stabgeom check nik23.hb-phase.range --params n=5,r=1/10,b1=1,c1=1/12,b2=1/5,c2=3,b3=1,c3=1/8,b4=1,c4=1/9,b5=1,c5=1</failure></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected" time="0.383"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.range.corrected.fixed-degree" time="3.767"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.hb-phase.rate.every-n" time="0.109"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary" time="0.099"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.necessary.fixed-degree" time="0.380"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.ineq3_8.sufficient" time="0.059"><failure message="refuted">a0 = 0, a1 = 0, a2 = 358819/6, a3 = 89414/3, a4 = 31913/3, a5 = 37145/9, a6 = 18323/24, a7 = 832/3, a8 = 113/2, a9 = 1: P̂ is not stable; V̂'Û - V̂Û' = 3792482137/27 - 74030515/2*x + 745006387/36*x^2 - 32047256/9*x^3 + 357741/2*x^4 &gt; 0 on [0, inf)
re-check: stabgeom check nik23.ineq3_8.sufficient --params n=9,r=1/4,b1=2,c1=13,b2=9,c2=13,b3=2,c3=9,b4=15,c4=1/3,d2=2,d3=1,d4=2/3,d5=2/3,d6=1/2,d7=1,d8=2</failure></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev" time="0.711"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.kuznetsov-nikolaev.fixed-degree" time="5.354"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11" time="0.137"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_11.fixed-degree" time="0.509"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary" time="7.382"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.necessary.fixed-degree" time="0.312"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.lemma3_2.sufficient" time="5.510"><failure message="refuted">a0 = 0, a1 = 0, a2 = 2425/112, a3 = 2003/60, a4 = 3359/70, a5 = 264/25, a6 = 151/14, a7 = 1: the (a0, a1) region is empty (exact), P̂ = 2425/112 + 2003/60*s + 3359/35*s^2 + 528/25*s^3 + 453/14*s^4 + 3*s^5 is stable
re-check: stabgeom check nik23.lemma3_2.sufficient --params n=7,r=1/4,b1=1,c1=1/10,b2=4,c2=10,b3=1/7,c3=3/2,b4=1,c4=1/3,d2=1,d3=7/6,d4=2,d5=3/5,d6=2,d7=1,d8=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2a.disconnected" time="3.924"><failure message="refuted">1 component(s) (exact); a1crit = 0; stable points right of it
re-check: stabgeom check nik23.sec2a.disconnected --params a3=5,A0=5,A1=5,A2=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex" time="0.668"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp" time="0.004"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.cusp.fixed-degree" time="0.020"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2" time="0.000"><failure message="refuted">the D-curve meets a0 = 0 at a1 ~ 0.187500 at x ~ 0.750000
re-check: stabgeom check nik23.sec2b.nonconvex.p2 --params a3=1,a4=1,a5=1</failure></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected" time="0.030"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.sec2b.nonconvex.p2.corrected.fixed-degree" time="0.032"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6" time="0.385"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_6.fixed-degree" time="7.278"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7" time="2.696"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.stmt3_7.fixed-degree" time="18.062"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola" time="0.404"><failure message="refuted">n = 3: P = 1 + s + 1/2*s^2 + s^3; &quot;all(coeff(P, k) &gt; 0, k, 0, n)&quot; true; &quot;stable(P)&quot; false (exact); a model of z3 4.8.12 (lienard-chipart, rlimit 1034), rationalised and re-checked exactly; re-checked by z3 as a ground formula in the routh encoding
re-check: stabgeom check nik23.stodola --params 'n=3,a[0]=1,a[1]=1,a[2]=1/2'</failure></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected" time="0.116"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.stodola.corrected.every-n" time="0.026"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1" time="2.792"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.every-n" time="0.012"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_1.fixed-degree" time="0.375"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected" time="0.405"><system-out>confirmed (exact-instances)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.corrected.fixed-degree" time="0.442"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary" time="0.450"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.necessary.fixed-degree" time="3.755"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.hb.sufficient" time="0.018"><failure message="refuted">a0 = 13, a1 = -5, a2 = 1: U has 1 of 1 roots positive, V 0 of 0; interlacing yes; arg(U + jV) not increasing on (0, inf); P is not stable
re-check: stabgeom check nik23.thm3_3.hb.sufficient --params n=2,r=1/2,b1=5,c1=13,b2=3,c2=1,b3=2,c3=1/11,b4=1/3,c4=9,flip=1</failure></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase" time="0.874"><system-out>confirmed (argued)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.every-n" time="0.112"><system-out>confirmed (proved)</system-out></testcase>
<testcase classname="nik23" name="nik23.thm3_3.phase.fixed-degree" time="3.137"><system-out>confirmed (proved)</system-out></testcase>
</testsuite></testsuites>
