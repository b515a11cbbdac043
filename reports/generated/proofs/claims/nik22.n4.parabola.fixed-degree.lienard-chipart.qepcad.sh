# nik22.n4.parabola.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n4.parabola.fixed-degree.lienard-chipart.qepcad
