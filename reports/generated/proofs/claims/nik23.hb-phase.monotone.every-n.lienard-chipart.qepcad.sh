# nik23.hb-phase.monotone.every-n, scale-normalised: s -> lambda s: U0 -> lambda^4 U0, V0 -> lambda^3 V0, dU0 -> lambda^2 dU0, dV0 -> lambda^1 dV0, om -> lambda^1 om; om = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.hb-phase.monotone.every-n.lienard-chipart.qepcad
