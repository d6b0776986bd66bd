"""The NMPC compiled to C gives the interpreter's solves bit for bit, and builds each problem once."""

import dataclasses

import numpy as np
import pytest

from config.sea import models as sea_models
from models.sea import nmpc, nmpc_codegen, usv
from tests.helpers import compose_config

pytestmark = pytest.mark.skipif(nmpc_codegen.compiler() is None, reason="no C compiler")


def _closed_loop(ctrl, p, steps=25):
    """A short closed loop toward a point past a head-on obstacle: every applied input and plan."""
    s = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    obs = np.array([[60.0, 2.0, -2.0, 0.0]])
    taus, plans = [], []
    for k in range(steps):
        N, ts = ctrl.s.horizon, ctrl.s.ts
        refs = np.zeros((6, N))
        refs[0] = s[0] + 3.0 * ts * np.arange(1, N + 1)
        refs[3] = 3.0
        res = ctrl.solve(s, refs, np.array([usv.steady_surge_force(3.0, p), 0.0]), obs)
        taus.append(res.tau)
        plans.append(res.plan)
        s = usv.rk4(s, res.tau, p, ts)
        obs[:, :2] += obs[:, 2:] * ts
    return np.array(taus), np.array(plans)


def test_compiled_solves_equal_the_interpreted_ones(tmp_path):
    cfg = compose_config("scenario=ship_head_on", "solver.horizon=12")
    p = sea_models.usv_of(cfg.vehicle)
    s = sea_models.nmpc_of(cfg.vehicle, cfg.solver, 1)
    assert s.codegen != "off"  # the shipped setting compiles
    compiled = nmpc.NMPC(p, s, tmp_path)
    interpreted = nmpc.NMPC(p, dataclasses.replace(s, codegen="off"))
    t_c, p_c = _closed_loop(compiled, p)
    t_i, p_i = _closed_loop(interpreted, p)
    assert np.array_equal(t_c, t_i) and np.array_equal(p_c, p_i)
    libs = list(tmp_path.glob("nmpc_*.so"))
    assert len(libs) == 1
    # the same problem again: the library is found, not rebuilt
    stamp = libs[0].stat().st_mtime_ns
    nmpc.NMPC(p, s, tmp_path)
    assert [f.stat().st_mtime_ns for f in tmp_path.glob("nmpc_*.so")] == [stamp]
    # another problem (two obstacles) is another library
    nmpc.NMPC(p, sea_models.nmpc_of(cfg.vehicle, cfg.solver, 2), tmp_path)
    assert len(list(tmp_path.glob("nmpc_*.so"))) == 2


def test_an_unknown_level_or_a_missing_compiler_is_one_line(monkeypatch):
    from config.errors import ConfigError

    with pytest.raises(ConfigError, match="solver.codegen"):
        compose_config("scenario=ship_head_on", "solver.codegen=fast")
    monkeypatch.setattr(nmpc_codegen, "compiler", lambda: None)
    with pytest.raises(ConfigError, match="no C compiler"):
        compose_config("scenario=ship_head_on")
    compose_config("scenario=ship_head_on", "solver.codegen=off")  # the interpreter needs none
