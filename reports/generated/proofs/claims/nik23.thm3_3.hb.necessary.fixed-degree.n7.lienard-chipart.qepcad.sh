# nik23.thm3_3.hb.necessary.fixed-degree (n = 7), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k]; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_3.hb.necessary.fixed-degree.n7.lienard-chipart.qepcad
