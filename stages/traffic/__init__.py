"""Stages of the traffic kind: simulate (every aircraft's DAA on one clock) -> metrics -> plot."""
