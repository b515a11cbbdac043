# nik23.kuznetsov-nikolaev (n = 7): QEPCAD B on the negation; FALSE is a proof.
qepcad +N200000000 < nik23.kuznetsov-nikolaev.n7.lienard-chipart.qepcad
