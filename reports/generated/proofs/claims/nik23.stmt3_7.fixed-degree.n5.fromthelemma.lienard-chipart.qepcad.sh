# nik23.stmt3_7.fixed-degree (n = 5, from the lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n5.fromthelemma.lienard-chipart.qepcad
