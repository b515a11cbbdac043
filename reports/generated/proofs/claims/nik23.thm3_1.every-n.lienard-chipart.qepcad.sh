# nik23.thm3_1.every-n, scale-normalised: s -> lambda s: al -> lambda^1 al, be -> lambda^2 be, dqu -> lambda^1 dqu, dqv -> lambda^1 dqv, om -> lambda^1 om; om = 1: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.thm3_1.every-n.lienard-chipart.qepcad
