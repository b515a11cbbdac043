# nik23.thm3_1.fixed-degree (n = 3), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k], x0 -> lambda^n x0, x1 -> lambda^(n - 1) x1, y0 -> lambda^n y0, y1 -> lambda^(n - 1) y1; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_1.fixed-degree.n3.lienard-chipart.qepcad
