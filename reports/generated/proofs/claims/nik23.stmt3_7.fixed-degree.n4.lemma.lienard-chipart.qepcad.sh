# nik23.stmt3_7.fixed-degree (n = 4, lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n4.lemma.lienard-chipart.qepcad
