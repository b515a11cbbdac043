# nik23.stmt3_7.fixed-degree (n = 9, lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n9.lemma.lienard-chipart.qepcad
