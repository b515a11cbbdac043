# nik23.kuznetsov-nikolaev.fixed-degree (n = 8, k = 0), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k]; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.kuznetsov-nikolaev.fixed-degree.n8.k0.lienard-chipart.qepcad
