# nik23.hb-phase.range.corrected.fixed-degree (n = 2), scale-normalised: s -> lambda s: a[k] -> lambda^(n - k) a[k], x -> lambda^2 x; a[n - 1] = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.hb-phase.range.corrected.fixed-degree.n2.lienard-chipart.qepcad
