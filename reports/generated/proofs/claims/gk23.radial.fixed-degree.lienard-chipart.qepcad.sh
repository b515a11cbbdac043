# gk23.radial.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < gk23.radial.fixed-degree.lienard-chipart.qepcad
