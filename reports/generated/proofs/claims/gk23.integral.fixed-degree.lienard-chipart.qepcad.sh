# gk23.integral.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < gk23.integral.fixed-degree.lienard-chipart.qepcad
