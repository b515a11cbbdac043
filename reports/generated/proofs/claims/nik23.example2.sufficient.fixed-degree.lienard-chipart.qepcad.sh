# nik23.example2.sufficient.fixed-degree: QEPCAD B on the negation; FALSE is a proof.
qepcad +N20000000 < nik23.example2.sufficient.fixed-degree.lienard-chipart.qepcad
