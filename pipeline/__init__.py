"""Orchestration: config schema, stage chains, cache, outputs, tables, replay."""
