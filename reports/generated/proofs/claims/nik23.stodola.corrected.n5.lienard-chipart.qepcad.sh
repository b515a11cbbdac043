# nik23.stodola.corrected (n = 5): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n5.lienard-chipart.qepcad
