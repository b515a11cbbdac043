# nik23.thm3_3.phase.every-n (conjunct 4): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.phase.every-n.conjunct4.lienard-chipart.qepcad
