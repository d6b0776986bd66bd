import numpy as np


class HoldPath:
    """Follows the global path and never avoids (the last-resort layer acts alone)."""

    def __init__(self, avoid, waypoints, target_ids, speed):
        self.wps, self.reach = waypoints, avoid.goal_reached_m

    def step(self, t, own, tracks, risks, st, events):
        # own: (x, y, psi, u, v, r); tracks: per target (x, P) of its PDAF track;
        # risks: per target (at_risk, t_cpa, d_cpa, range); st: PlannerState; events: the run's log
        if np.linalg.norm(own[:2] - self.wps[st.wp_idx]) <= self.reach:
            if st.wp_idx == len(self.wps) - 1:
                return None
            st.wp_idx += 1
        return self.wps[st.wp_idx]

    def layer_acted(self, t, own, tracks, nearest, st, events):
        events.append({"t": t, "kind": "noted by HoldPath"})

    def starboard_only(self, st):
        return False
