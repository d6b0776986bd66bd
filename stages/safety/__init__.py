"""Stages of the safety kind: simulate (a batch of weighted encounters, each flown unmitigated and
mitigated) -> metrics -> plot."""
