"""Project configuration: one schema module per scenario kind, the composed experiment, checks and errors."""
