"""Nonlinear MPC of the USV with moving-obstacle constraints (CasADi; fatrop or IPOPT).

Multiple shooting over N steps of Ts (RK4 of models.sea.usv):

    min  sum_k ||x_{k+1} - x_ref,k||^2_Q + ||u_k - u_ref||^2_R
    s.t. x_0 = x(t),  x_{k+1} = RK4(x_k, u_k),  u_min <= u_k <= u_max,
         (x_{k+1} - xo_j(t_{k+1}))^2 + (y_{k+1} - yo_j(t_{k+1}))^2 + e_kj >= (r_own + r_j + S_b)^2,
         e_kj >= 0, with w_e * sum e_kj added to the cost

with every obstacle j predicted at constant velocity.  The slack e keeps the
problem feasible when the clearance cannot be met any more (a heavy penalty,
not a hard wall: w_e = 0 restores the hard constraint).  Built once with CasADi
SX symbols, stage by stage (x_0, u_0, x_1, u_1, e_1, ..., x_N, e_N; per stage the
shooting gap, then that stage's constraints) -- the layout of an optimal control
problem that fatrop (Vanroye et al., 2023) solves with a Riccati recursion instead
of a general sparse factorisation (``nlp_solver``: "fatrop", or "ipopt" with MUMPS
on the same NLP).  Each solve warm-starts from the previous solution shifted by one
step (IPOPT: primal and dual; fatrop: primal).  A failed solve is reported, and the
controller falls back to the previous plan's next input, or to holding the surge
force with zero yaw moment.  An iterate returned at the iteration limit is used
when it satisfies every constraint to ``ACCEPT_VIOLATION``; a failed solve is
retried once from a cold start that turns to starboard before falling back.

With ``codegen`` set (a gcc -O level), the NLP's functions are compiled to C once
(models.sea.nmpc_codegen) and the solver evaluates compiled code: the same iterates
and plans, bit for bit, in less time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.sea import nmpc_codegen, usv

SOLVERS = ("fatrop", "ipopt")  # the NLP solvers a config may name

ACCEPT_VIOLATION = 1e-6  # a max-iteration iterate this feasible is used (dynamics defects, m and rad)


@dataclass(frozen=True)
class NMPCSettings:
    horizon: int
    ts: float
    q: tuple  # weights on (x, y, psi, u, v, r)
    r: tuple  # weights on (tau_u, tau_r)
    u_min: tuple
    u_max: tuple
    n_obstacles: int
    clearance: float  # r_own + r_obs + S_b, m
    slack_weight: float  # cost per m^2 of clearance shortfall (soft constraint; 0 = hard)
    cost_scale: float  # every cost term is multiplied by this (conditioning only; same optimum)
    max_iter: int
    tol: float
    mu_init: float  # initial barrier parameter (small: the warm start is near the optimum)
    warm_start_push: float  # IPOPT warm_start_(mult_)bound_push: keep the warm start where it is
    codegen: str  # "off": CasADi's SX virtual machine; "O0".."O3": compiled C at that gcc level
    nlp_solver: str  # "fatrop" (structure-exploiting interior point) or "ipopt"


@dataclass
class SolveResult:
    tau: np.ndarray
    ok: bool
    status: str
    fallback: bool
    plan: np.ndarray  # (6, N+1) predicted states


class NMPC:
    """One compiled NMPC problem with its warm-start memory."""

    def __init__(self, params: usv.USVParams, s: NMPCSettings, library_dir=None):
        """``library_dir``: where compiled NLP libraries are kept (``codegen`` on; default: a
        folder in the temporary directory)."""
        import casadi as ca  # lazy: start-up (casadi about 0.4 s to import), only this path needs it

        if s.nlp_solver not in SOLVERS:
            raise ValueError(f"NLP solver {s.nlp_solver!r}: expected one of {', '.join(SOLVERS)}")
        self.s = s
        N, n_obs = s.horizon, s.n_obstacles
        soft = s.slack_weight > 0 and n_obs > 0
        n_e = n_obs if soft else 0
        X = [ca.SX.sym(f"x{k}", 6) for k in range(N + 1)]
        U = [ca.SX.sym(f"u{k}", 2) for k in range(N)]
        E = [ca.SX.sym(f"e{k}", n_e if k else 0) for k in range(N + 1)]
        P = ca.SX.sym("P", 6 + 6 * N + 2 + 4 * n_obs)
        x0 = P[0:6]
        refs = ca.reshape(P[6 : 6 + 6 * N], 6, N)
        uref = P[6 + 6 * N : 8 + 6 * N]
        obs = ca.reshape(P[8 + 6 * N :], 4, n_obs) if n_obs else None
        Q, R = ca.DM(list(s.q)) * s.cost_scale, ca.DM(list(s.r)) * s.cost_scale
        stack = lambda items: ca.vertcat(*items)  # noqa: E731
        w, g, lbg, ubg, lbx, ubx, J = [], [], [], [], [], [], 0
        nx, nu, ng = [], [], []
        for k in range(N + 1):  # stage k: x_k, u_k (k < N), e_k (k > 0); gap to x_{k+1}, then stage k's rows
            w += [X[k], *([U[k]] if k < N else []), E[k]]
            lbx += [-np.inf] * 6 + (list(s.u_min) if k < N else []) + [0.0] * E[k].shape[0]
            ubx += [np.inf] * 6 + (list(s.u_max) if k < N else []) + [np.inf] * E[k].shape[0]
            nx.append(6)
            nu.append((2 if k < N else 0) + E[k].shape[0])
            if k < N:
                g.append(X[k + 1] - usv.rk4(X[k], U[k], params, s.ts, lib=ca, vstack=stack))
                lbg += [0.0] * 6
                ubg += [0.0] * 6
                J += ca.sum1(R * (U[k] - uref) ** 2)
            if k == 0:
                g.append(X[0] - x0)
                lbg += [0.0] * 6
                ubg += [0.0] * 6
                ng.append(6)
                continue
            e = X[k] - refs[:, k - 1]
            J += ca.sum1(Q * e**2)
            t = s.ts * k
            for j in range(n_obs):
                ox, oy = obs[0, j] + obs[2, j] * t, obs[1, j] + obs[3, j] * t
                gap = (X[k][0] - ox) ** 2 + (X[k][1] - oy) ** 2
                if soft:
                    gap = gap + E[k][j]
                    J += s.slack_weight * s.cost_scale * E[k][j]
                g.append(gap)
                lbg.append(s.clearance**2)
                ubg.append(ca.inf)
            ng.append(n_obs)
        nlp = {"x": ca.vertcat(*w), "f": J, "g": ca.vertcat(*g), "p": P}
        if s.nlp_solver == "fatrop":
            plugin = "fatrop"
            opts = {
                "structure_detection": "manual",
                "N": N,
                "nx": nx,
                "nu": nu,
                "ng": ng,
                "print_time": 0,
                "error_on_fail": False,
                "fatrop": {"print_level": 0, "max_iter": s.max_iter, "tol": s.tol, "mu_init": s.mu_init},
            }
        else:
            plugin = "ipopt"
            opts = {
                "ipopt.print_level": 0,
                "print_time": 0,
                "ipopt.max_iter": s.max_iter,
                "ipopt.tol": s.tol,
                "ipopt.warm_start_init_point": "yes",
                "ipopt.mu_init": s.mu_init,
                "ipopt.sb": "yes",
                "ipopt.warm_start_bound_push": s.warm_start_push,
                "ipopt.warm_start_mult_bound_push": s.warm_start_push,
            }
        self._solver = ca.nlpsol("nmpc", plugin, nlp, opts)
        if s.codegen != "off":
            if nmpc_codegen.compiler() is None:
                nmpc_codegen.warn_no_compiler(s.codegen)  # interpreted: the same iterates, bit for bit
            else:
                self._solver = ca.nlpsol(
                    "nmpc", plugin, nmpc_codegen.library(self._solver, s.codegen, library_dir), opts
                )
        # where each stage's state and input sit in the decision vector
        offsets = np.cumsum([0] + [a + b for a, b in zip(nx, nu)])
        self._ix = offsets[:-1, None] + np.arange(6)
        self._iu = offsets[:-2, None] + 6 + np.arange(2)
        self._nw = int(offsets[-1])
        self._ie = np.setdiff1d(np.arange(self._nw), np.concatenate([self._ix.ravel(), self._iu.ravel()]))  # slacks
        self._lbg, self._ubg = np.array(lbg, float), np.array(ubg, float)
        self._lbx, self._ubx = np.array(lbx, float), np.array(ubx, float)
        self._lbx_starboard = self._lbx.copy()  # yaw moment bounded to [0, tau_r_max]
        self._lbx_starboard[self._iu[:, 1]] = max(0.0, s.u_min[1])
        self._w0 = None
        self._lam = None
        self._last_plan_u = None

    def _guess(self, state, tau):
        """A cold start: every state at ``state``, every input ``tau``, no slack."""
        w = np.zeros(self._nw)
        w[self._ix] = np.asarray(state, float)
        w[self._iu] = tau
        return w

    def _attempt(self, args):
        sol = self._solver(**args)
        stats = self._solver.stats()
        status = str(stats["return_status"])
        wopt = np.array(sol["x"]).ravel()
        ok = bool(stats["success"]) and bool(np.all(np.isfinite(wopt)))
        if not ok and stats["iter_count"] >= self.s.max_iter and np.all(np.isfinite(wopt)):
            g = np.array(sol["g"]).ravel()
            violation = np.maximum(self._lbg - g, 0) + np.maximum(g - self._ubg, 0)
            ok = bool(violation.max() <= ACCEPT_VIOLATION)  # a feasible last iterate is still a plan
        return sol, status, wopt, ok

    def reset(self):
        """Forget the warm start (the next solve starts cold)."""
        self._w0, self._lam, self._last_plan_u = None, None, None

    def solve(self, state, refs, u_ref, obstacles, starboard_only=False) -> SolveResult:
        """refs (6, N): reference states at t+Ts..t+N Ts; obstacles (n_obs, 4): x, y, vx, vy.

        ``starboard_only`` bounds the yaw moment to [0, tau_r_max] over the
        horizon (a give-way or Rule 17 manoeuvre never turns to port).
        """
        s = self.s
        N = s.horizon
        obs = np.asarray(obstacles, float).reshape(s.n_obstacles, 4)
        p = np.concatenate([state, np.asarray(refs).T.ravel(), u_ref, obs.ravel()])
        if self._w0 is None:
            self._w0 = self._guess(state, u_ref)
        lbx = self._lbx_starboard if starboard_only else self._lbx
        args = dict(x0=self._w0, p=p, lbx=lbx, ubx=self._ubx, lbg=self._lbg, ubg=self._ubg)
        if self._lam is not None and s.nlp_solver == "ipopt":
            args.update(lam_x0=self._lam[0], lam_g0=self._lam[1])
        sol, status, wopt, ok = self._attempt(args)
        if not ok:  # retry once from a cold start that turns to starboard
            args.update(x0=self._guess(state, [u_ref[0], 0.5 * s.u_max[1]]))
            args.pop("lam_x0", None)
            args.pop("lam_g0", None)
            sol, status, wopt, ok = self._attempt(args)
        Xo, Uo = wopt[self._ix].T, wopt[self._iu].T
        if ok:
            w0 = wopt.copy()  # shifted by one step; the last stage repeats
            w0[self._ix[:-1]], w0[self._ix[-1]] = wopt[self._ix[1:]], wopt[self._ix[-1]]
            w0[self._iu[:-1]], w0[self._iu[-1]] = wopt[self._iu[1:]], wopt[self._iu[-1]]
            w0[self._ie] = 0.0
            self._w0 = w0
            self._lam = (sol["lam_x"], sol["lam_g"])
            self._last_plan_u = Uo
            return SolveResult(tau=Uo[:, 0].copy(), ok=True, status=status, fallback=False, plan=Xo)
        # fallback: the previous plan's next input, else keep surge force and no yaw moment
        self._w0, self._lam = None, None
        if self._last_plan_u is not None and self._last_plan_u.shape[1] > 1:
            tau = self._last_plan_u[:, 1].copy()
            self._last_plan_u = self._last_plan_u[:, 1:]
        else:
            tau = np.array([u_ref[0], 0.0])
        tau = np.clip(np.nan_to_num(tau), s.u_min, s.u_max)
        return SolveResult(
            tau=tau, ok=False, status=status, fallback=True, plan=np.tile(np.asarray(state)[:, None], N + 1)
        )
