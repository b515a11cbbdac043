# nik23.thm3_1.fixed-degree (n = 3): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_1.fixed-degree.n3.lienard-chipart.qepcad
