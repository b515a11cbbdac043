# nik23.stodola.corrected (n = 2): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n2.lienard-chipart.qepcad
