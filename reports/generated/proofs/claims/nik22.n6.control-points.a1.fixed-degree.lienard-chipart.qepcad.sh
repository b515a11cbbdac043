# nik22.n6.control-points.a1.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n6.control-points.a1.fixed-degree.lienard-chipart.qepcad
