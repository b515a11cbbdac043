# nik22.n3.region.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n3.region.fixed-degree.lienard-chipart.qepcad
