"""Ground-risk mathematics (docs/models.md B): ballistic descent, impact kernel, exposure, risk map, routing."""
