import math

from models.air.resolution.resolvers import Manoeuvre, Proposal


class TurnRight:
    """Turn right by ``degrees`` at the first alert."""

    def __init__(self, degrees):
        self.name, self.degrees = "turn_right", float(degrees)

    def propose(self, enc):
        k = enc.k_alert
        vx, vy = enc.air_states[k, enc.ownship, 3:5]
        track = math.atan2(vx, vy) % (2 * math.pi)
        return Proposal(step=k, manoeuvres=(Manoeuvre("track_right", "track", 1, track + math.radians(self.degrees)),))

    def controller(self, intruders, t0, dt, n):
        return None
