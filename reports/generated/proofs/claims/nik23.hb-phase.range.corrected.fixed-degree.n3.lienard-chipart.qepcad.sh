# nik23.hb-phase.range.corrected.fixed-degree (n = 3): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.hb-phase.range.corrected.fixed-degree.n3.lienard-chipart.qepcad
