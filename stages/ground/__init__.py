"""Stages of the ground kind: simulate -> detect -> resolve -> score -> plot."""
