"""Fuzz: every field of every kind's config, and the readers of external formats, fed bad values.

The contract: a clean user error (``UserError``: one line naming the field) or a config whose
every number is finite -- never another exception, never a NaN on its way to a verdict.  Runs
stop at validation, so the suite stays fast.
"""

import math
import random

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from omegaconf import OmegaConf

from config import experiment
from config.checks import finite_everywhere
from config.errors import UserError
from formats import daa, imazu
from pipeline.compose import compose_raw
from tests.conftest import SHARED

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

BASES = {
    "air": [],
    "air_bands": ["solver=daidalus_bands"],
    "air_tcas": ["solver=tcas2"],
    "air_ca": ["detector=ca"],
    "sea": ["scenario=ship_head_on"],
    "sea_imazu": ["scenario=imazu"],
    "ground": ["experiment=groundrisk_daejeon"],
    "safety": ["scenario=safety_uncor"],
}
BAD = [math.nan, math.inf, -math.inf, 0, 0.0, -1, -1e-3, 1e30, -1e30, "x", "", None, [], True, 1.5]


def _leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _leaves(v, (*path, i))
    else:
        yield path


@pytest.fixture(scope="module", params=list(BASES))
def base(request):
    raw = OmegaConf.to_container(compose_raw(BASES[request.param]), resolve=True)
    raw.pop("hydra", None)
    return request.param, raw, [p for p in _leaves(raw) if p]


def _set(tree, path, value):
    node = tree
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_every_field_rejects_or_stays_finite(base, data):
    import copy

    name, raw, leaves = base
    path = data.draw(st.sampled_from(leaves), label="field")
    value = data.draw(st.sampled_from(BAD), label="value")
    tree = copy.deepcopy(raw)
    _set(tree, path, value)
    try:
        cfg = experiment.build(OmegaConf.create(tree))
    except UserError as exc:
        msg = str(exc)
        assert "\n" not in msg.strip() and ":" in msg, msg  # one line: "<field>: ..."
        return
    finite_everywhere(cfg, "")  # accepted: nothing non-finite gets through


# ---------------------------------------------------------------- readers

DAA = SHARED / "oracle" / "daidalus" / "scenarios" / "H1.daa"
PAIRS = SHARED / "oracle" / "daidalus" / "pairs_input.csv"
IMAZU = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"
JUNK = ["nan", "inf", "-inf", "abc", "", "1e400", "95", "-200", "[ft]", "[ms]", "\x00\x01", "1.5"]


def _mutate(text: str, rnd: random.Random) -> str:
    lines = text.splitlines()
    op = rnd.randrange(4)
    if op == 0:  # truncated
        return text[: rnd.randrange(len(text))]
    k = rnd.randrange(len(lines))
    toks = lines[k].replace(",", " , ").split()
    if op == 1 and toks:  # one token replaced
        toks[rnd.randrange(len(toks))] = rnd.choice(JUNK)
        lines[k] = " ".join(toks).replace(" , ", ",")
    elif op == 2:  # a line dropped or duplicated
        lines.insert(k, lines[k]) if rnd.random() < 0.5 else lines.pop(k)
    else:  # garbage bytes
        lines[k] = "".join(chr(rnd.randrange(1, 255)) for _ in range(rnd.randrange(1, 40)))
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("src,reader", [(DAA, "daa"), (PAIRS, "pairs"), (IMAZU, "imazu")])
def test_readers_reject_or_read_finite_states(tmp_path, src, reader):
    if not src.is_file():
        pytest.skip("shared/oracle not present beside the checkout")
    text = src.read_text()
    rnd = random.Random(20261215)
    for n in range(120):
        f = tmp_path / f"m{n}{src.suffix}"
        f.write_text(_mutate(text, rnd), errors="replace")
        try:
            if reader == "imazu":
                own, targets = imazu.load_case(f, 1 + n % 11, 25.0, 0.25)
                vals = [own["x_m"], own["y_m"], own["speed_mps"], *[t["speed_mps"] for t in targets]]
                assert np.isfinite(vals).all()
            else:
                enc = daa.read_encounters(f)
                assert np.isfinite(enc.own).all() and np.isfinite(enc.intr).all()
                assert (enc.alerter >= 1).all()
        except UserError as exc:
            assert "\n" not in str(exc).strip()
