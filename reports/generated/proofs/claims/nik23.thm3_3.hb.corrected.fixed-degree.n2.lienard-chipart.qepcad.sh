# nik23.thm3_3.hb.corrected.fixed-degree (n = 2): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.hb.corrected.fixed-degree.n2.lienard-chipart.qepcad
