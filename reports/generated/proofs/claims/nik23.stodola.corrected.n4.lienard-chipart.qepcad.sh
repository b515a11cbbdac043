# nik23.stodola.corrected (n = 4): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n4.lienard-chipart.qepcad
