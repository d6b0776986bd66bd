"""The flown aircraft: performance (OpenAP), point-mass dynamics, waypoint guidance, the flight plan and the fast-time simulation on one clock (thesis ch. 3.3)."""
