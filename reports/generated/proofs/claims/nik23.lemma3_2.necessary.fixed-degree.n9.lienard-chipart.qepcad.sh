# nik23.lemma3_2.necessary.fixed-degree (n = 9), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k]; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.lemma3_2.necessary.fixed-degree.n9.lienard-chipart.qepcad
