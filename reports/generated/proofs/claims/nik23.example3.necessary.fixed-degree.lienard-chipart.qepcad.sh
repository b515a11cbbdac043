# nik23.example3.necessary.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.example3.necessary.fixed-degree.lienard-chipart.qepcad
