# nik22.n5.mu2: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n5.mu2.lienard-chipart.qepcad
