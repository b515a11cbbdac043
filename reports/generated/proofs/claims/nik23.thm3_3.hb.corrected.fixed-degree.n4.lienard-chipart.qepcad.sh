# nik23.thm3_3.hb.corrected.fixed-degree (n = 4): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.hb.corrected.fixed-degree.n4.lienard-chipart.qepcad
