# nik23.stodola.corrected (n = 3): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.n3.lienard-chipart.qepcad
