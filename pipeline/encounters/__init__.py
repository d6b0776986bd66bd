"""The daa-encounters command: encounter-model sampling and tracks from the command line."""
