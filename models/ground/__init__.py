"""Ground-risk mathematics (SPEC B): ballistic descent, impact kernel, exposure, risk map, routing."""
