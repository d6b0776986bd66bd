"""Surveillance: what the ownship's sensors measure of an intruder, and the tracker the DAA reads."""
