# nik23.thm3_3.phase.every-n (conjunct 2): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.phase.every-n.conjunct2.lienard-chipart.qepcad
