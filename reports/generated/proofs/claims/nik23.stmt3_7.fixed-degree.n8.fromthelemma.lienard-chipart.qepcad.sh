# nik23.stmt3_7.fixed-degree (n = 8, from the lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n8.fromthelemma.lienard-chipart.qepcad
