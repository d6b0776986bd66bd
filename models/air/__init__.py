"""Air domain mathematics (docs/models.md A): fast-time simulation, DO-365 Well Clear, bands, TCAS II, resolution."""
