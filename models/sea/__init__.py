"""Ship mathematics (docs/models.md C): USV dynamics, NMPC, radar, PDAF, COLREGs."""
