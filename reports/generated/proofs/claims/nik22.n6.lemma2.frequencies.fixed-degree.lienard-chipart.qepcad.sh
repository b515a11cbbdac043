# nik22.n6.lemma2.frequencies.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n6.lemma2.frequencies.fixed-degree.lienard-chipart.qepcad
