# nik23.stmt3_7.fixed-degree (n = 6, lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N200000000 < nik23.stmt3_7.fixed-degree.n6.lemma.lienard-chipart.qepcad
