"""Stages of the sea kind: a closed loop (simulate, with detect / resolve / recover per step) -> score -> plot."""
