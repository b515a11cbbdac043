# nik23.stodola.corrected (n = 1): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n1.lienard-chipart.qepcad
