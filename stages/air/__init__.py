"""Stages of the air kind: simulate -> detect -> plot."""
