"""Traffic at scale: random en-route traffic, every aircraft's DAA on one clock, and the resolution of every alert."""
