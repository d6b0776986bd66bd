"""fatrop and IPOPT solve the same stage-wise NLP: the same plans to their tolerance."""

import dataclasses

import numpy as np
import pytest

from config.errors import ConfigError
from config.sea import models as sea_models
from models.sea import nmpc
from tests.helpers import compose_config
from tests.models.test_nmpc_codegen import _closed_loop


def test_fatrop_and_ipopt_fly_the_same_closed_loop():
    cfg = compose_config("scenario=ship_head_on", "solver.horizon=12", "solver.codegen=off")
    p = sea_models.usv_of(cfg.vehicle)
    s = sea_models.nmpc_of(cfg.vehicle, cfg.solver, 1)
    assert s.nlp_solver == "fatrop"  # the shipped solver
    t_f, p_f = _closed_loop(nmpc.NMPC(p, s), p)
    t_i, p_i = _closed_loop(nmpc.NMPC(p, dataclasses.replace(s, nlp_solver="ipopt")), p)
    assert not np.array_equal(p_f, p_i)  # two solvers, not one twice
    assert np.abs(p_f[:, :2] - p_i[:, :2]).max() < 1e-3  # positions over the horizon, m
    assert np.abs(t_f - t_i).max() <= 1e-3 * np.abs(t_i).max()


def test_an_unknown_solver_is_one_line():
    with pytest.raises(ConfigError, match="solver.nlp_solver: got 'snopt'"):
        compose_config("scenario=ship_head_on", "solver.nlp_solver=snopt")
