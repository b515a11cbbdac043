# nik23.stmt3_6.fixed-degree (n = 9, lemma), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k]; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.stmt3_6.fixed-degree.n9.lemma.lienard-chipart.qepcad
