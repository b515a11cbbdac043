# nik23.lemma3_2.necessary.fixed-degree (n = 6): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.lemma3_2.necessary.fixed-degree.n6.lienard-chipart.qepcad
