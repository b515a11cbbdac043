# nik22.n5.lemma2.corrected.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik22.n5.lemma2.corrected.fixed-degree.lienard-chipart.qepcad
