# nik23.stodola.corrected.every-n: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stodola.corrected.every-n.lienard-chipart.qepcad
