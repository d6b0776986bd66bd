"""Air domain mathematics (SPEC A): fast-time simulation, DO-365 Well Clear, bands, TCAS II, resolution."""
