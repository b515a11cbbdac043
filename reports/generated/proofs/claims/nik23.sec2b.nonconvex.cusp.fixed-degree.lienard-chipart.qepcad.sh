# nik23.sec2b.nonconvex.cusp.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.sec2b.nonconvex.cusp.fixed-degree.lienard-chipart.qepcad
