"""TCAS II: sensitivity levels, TA/RA detection and RA selection, and an intruder that responds with TCAS II on board."""
