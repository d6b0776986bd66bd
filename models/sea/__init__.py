"""Ship mathematics (SPEC C): USV dynamics, NMPC, radar, PDAF, COLREGs."""
