# nik23.stmt3_7.fixed-degree (n = 9, from the lemma): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_7.fixed-degree.n9.fromthelemma.lienard-chipart.qepcad
