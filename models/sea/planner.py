"""The planner of the sea closed loop as a protocol: what the loop asks of any planner (the path
followed, the COLREGs avoidance and the return), and the state it keeps between control steps.

``stages.sea.components.ColregsPlanner`` is the project's own; a user's class with these methods is
chosen by config alone (``solver.planner._target_``, ``docs/howto/planner.md``)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

PATH, AVOID = 0, 1


@dataclass
class PlannerState:
    """Where the own ship is going: the global path (``mode`` PATH, next waypoint ``wp_idx``) or the
    avoidance of target ``avoid_target`` (AVOID, its encounter type and tangent waypoint)."""

    mode: int = PATH
    wp_idx: int = 0
    avoid_wp: np.ndarray | None = None
    avoid_target: int = -1
    avoid_kind: str | None = None


class Planner(Protocol):
    """What the closed loop asks of a planner.

    A planner is a class built as ``Planner(avoid, waypoints, target_ids, speed)``:

    Parameters
    ----------
    avoid : models.sea.colregs.AvoidanceParams
        The avoidance parameters (safety radius, CPA limits, goal-reached distance, ...), SI.
    waypoints : numpy.ndarray, shape (W, 2)
        The global path, x (east) and y (north) in m.
    target_ids : tuple of str
        The targets' ids, in the order of ``tracks``.
    speed : float
        The own ship's service speed, m/s.

    Notes
    -----
    Choose one by config alone: ``solver.planner._target_=module.Class`` (``docs/howto/planner.md``).
    The loop checks every goal (finite, within 200 km of the own ship) and turns an exception the
    plug-in raises into one line naming it.
    """

    def step(self, t: float, own: np.ndarray, tracks: list, risks: list, st: PlannerState, events: list):
        """The goal point of this control step.

        Parameters
        ----------
        t : float
            Simulation time, s.
        own : numpy.ndarray, shape (6,)
            The own ship's state: x, y (m), heading psi (rad, from the x axis: the velocity is
            (u cos psi - v sin psi, u sin psi + v cos psi)), surge u, sway v (m/s), yaw rate r (rad/s).
        tracks : list of (numpy.ndarray, numpy.ndarray)
            Per target its tracked state (x, y, vx, vy; m, m/s) and its 4 x 4 covariance.
        risks : list of tuple
            Per target the collision-risk test of ``stages.sea.detect.risks``: (at risk, TCPA s,
            DCPA m, range m).
        st : PlannerState
            The planner's state, changed in place (mode, next waypoint, avoided target).
        events : list of dict
            The run's event log; append ``{"t": t, "kind": ..., ...}`` to record a decision.

        Returns
        -------
        numpy.ndarray of shape (2,) or None
            The goal (x, y) in m for the NMPC, or None once the last waypoint is reached.
        """

    def layer_acted(self, t: float, own: np.ndarray, tracks: list, nearest: int, st: PlannerState, events: list):
        """The last-resort layer took over from the NMPC this step.

        Parameters
        ----------
        t, own, tracks, st, events
            As in :meth:`step`.
        nearest : int
            Index of the closest target, the one the layer acted on.
        """

    def starboard_only(self, st: PlannerState) -> bool:
        """Whether the NMPC may pass this step's avoided target on its starboard side only.

        Parameters
        ----------
        st : PlannerState
            The planner's state after :meth:`step`.

        Returns
        -------
        bool
            True bounds the yaw moment to starboard over the horizon (a give-way or Rule 17 turn).
        """
