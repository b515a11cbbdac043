# nik23.sec2b.nonconvex.p2.corrected.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.sec2b.nonconvex.p2.corrected.fixed-degree.lienard-chipart.qepcad
