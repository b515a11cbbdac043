# nik23.kuznetsov-nikolaev (n = 6): QEPCAD B on the negation; FALSE is a proof.
qepcad +N200000000 < nik23.kuznetsov-nikolaev.n6.lienard-chipart.qepcad
