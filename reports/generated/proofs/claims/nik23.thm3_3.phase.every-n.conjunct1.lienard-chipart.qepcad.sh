# nik23.thm3_3.phase.every-n (conjunct 1): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.phase.every-n.conjunct1.lienard-chipart.qepcad
