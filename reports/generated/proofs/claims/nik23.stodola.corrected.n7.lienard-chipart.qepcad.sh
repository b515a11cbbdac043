# nik23.stodola.corrected (n = 7): QEPCAD B on the negation; FALSE is a proof.
qepcad +N200000000 < nik23.stodola.corrected.n7.lienard-chipart.qepcad
