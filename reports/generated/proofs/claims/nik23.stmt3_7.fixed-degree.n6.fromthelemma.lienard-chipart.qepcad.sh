# nik23.stmt3_7.fixed-degree (n = 6, from the lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N200000000 < nik23.stmt3_7.fixed-degree.n6.fromthelemma.lienard-chipart.qepcad
