# nik23.hb-phase.monotone.fixed-degree (n = 4): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.hb-phase.monotone.fixed-degree.n4.lienard-chipart.qepcad
