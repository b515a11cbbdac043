# nik23.thm3_3.hb.corrected.fixed-degree (n = 3): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.hb.corrected.fixed-degree.n3.lienard-chipart.qepcad
