"""Pipeline stages: pure functions of plain data (config dataclasses, arrays)."""
