"""The stage cache: the signed store and what a stage's key covers."""
