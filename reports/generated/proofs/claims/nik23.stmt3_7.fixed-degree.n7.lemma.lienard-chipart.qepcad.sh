# nik23.stmt3_7.fixed-degree (n = 7, lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n7.lemma.lienard-chipart.qepcad
