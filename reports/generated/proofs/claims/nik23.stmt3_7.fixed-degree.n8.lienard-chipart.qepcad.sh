# nik23.stmt3_7.fixed-degree (n = 8): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n8.lienard-chipart.qepcad
