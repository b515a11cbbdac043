# nik23.stodola.corrected (n = 6): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n6.lienard-chipart.qepcad
