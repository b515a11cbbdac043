# nik23.kuznetsov-nikolaev (n = 3): QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.kuznetsov-nikolaev.n3.lienard-chipart.qepcad
