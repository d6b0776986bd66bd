"""The stage cache: keys computed from the import graph, the inputs and the bytes of input files."""

import errno
import hashlib
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import joblib
import pytest

from pipeline.cache import keys as cache_keys
from pipeline.cache import store as cache
from tests.conftest import ROOT, SHARED
from tests.helpers import run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

AIR_STAGES = ["simulate", "detect", "bands", "resolve", "recover", "score", "plot"]
PACKAGES = ("models", "config", "formats", "reports", "stages", "pipeline")


def test_import_closure_is_transitive_and_sees_lazy_imports():
    score = cache_keys.import_closure("stages.air.score")
    assert "models.air.bands.kernels" in score  # score -> recover -> resolve -> models.air.bands.solver -> kernels
    assert "models.air.bands.maneuvers" in score and "models.geo" in score and "models.air.flight.aircraft" in score
    sim = cache_keys.import_closure("stages.air.simulate")
    assert (
        "models.air.bands.solver" not in sim
        and "models.air.wellclear.dwc" not in sim
        and "config.air.schema" not in sim
    )


def _versions(root):
    code = f"""
import sys; sys.path.insert(0, {str(root)!r})
from pipeline.cache import keys as cache_keys
print(*[cache_keys.code_version('stages.air.' + s) for s in {AIR_STAGES!r}])
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    return dict(zip(AIR_STAGES, out))


@pytest.mark.parametrize(
    "module,changed",
    [
        ("models/air/bands/kernels.py", {"bands", "resolve", "recover", "score"}),
        ("models/air/bands/maneuvers.py", {"bands", "resolve", "recover", "score"}),
        ("models/air/wellclear/dwc.py", {"detect", "bands", "resolve", "recover", "score"}),
        ("models/air/flight/aircraft.py", {"simulate", "detect", "resolve", "recover", "score"}),
        ("reports/io.py", {"plot"}),
    ],
)
def test_editing_a_module_changes_exactly_the_stages_that_import_it(tmp_path, module, changed):
    root = tmp_path / "proj"
    for pkg in PACKAGES:
        shutil.copytree(ROOT / pkg, root / pkg, ignore=shutil.ignore_patterns("__pycache__"))
    before = _versions(root)
    with open(root / module, "a") as fh:
        fh.write("\n# an edit\n")
    after = _versions(root)
    assert {s for s in AIR_STAGES if before[s] != after[s]} == changed


def _imazu_copy(tmp_path):
    src = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"
    if not src.is_file():
        pytest.skip("shared/oracle not present beside the checkout")
    dst = tmp_path / "imazu.csv"
    shutil.copy(src, dst)
    return dst


def test_editing_an_input_file_recomputes(tmp_path, monkeypatch):
    from formats import imazu

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)  # the store's own folder, not CI's
    path = _imazu_copy(tmp_path)
    store = cache.Cache(True, str(tmp_path / "c"))
    first = store.run("load", imazu.load_case, str(path), 1, 25.0, 0.25)
    store.run("load", imazu.load_case, str(path), 1, 25.0, 0.25)
    lines = path.read_text().splitlines()
    hdr = lines[0].split(",")
    col = hdr.index("speed_kn")
    for k, ln in enumerate(lines[1:], 1):
        cells = ln.split(",")
        cells[col] = str(float(cells[col]) * 2)
        lines[k] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n")
    second = store.run("load", imazu.load_case, str(path), 1, 25.0, 0.25)
    assert [r.hit for r in store.records] == [False, True, False]
    assert second[0]["speed_mps"] == pytest.approx(2 * first[0]["speed_mps"])


@pytest.mark.parametrize("entry", [b"not a pickle", "other-key"])
def test_unreadable_or_foreign_entry_is_recomputed_with_a_warning(tmp_path, caplog, monkeypatch, entry):
    from formats import imazu

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)  # the store's own folder, not CI's
    path = _imazu_copy(tmp_path)
    store = cache.Cache(True, str(tmp_path / "c"))
    good = store.run("load", imazu.load_case, str(path), 2, 25.0, 0.25)
    (pkl,) = (tmp_path / "c" / "load").glob("*.pkl")
    if isinstance(entry, bytes):
        pkl.write_bytes(entry)
    else:  # a well-formed entry (digest intact) of another key
        buf = io.BytesIO()
        joblib.dump({"key": entry, "result": "something else"}, buf)
        pkl.write_bytes(cache.MAGIC + cache.signature(buf.getvalue()) + b"\n" + buf.getvalue())
    with caplog.at_level("WARNING", logger="pipeline"):
        again = store.run("load", imazu.load_case, str(path), 2, 25.0, 0.25)
    assert again == good and not store.records[-1].hit
    assert len([r for r in caplog.records if r.levelname == "WARNING"]) == 1
    assert store.run("load", imazu.load_case, str(path), 2, 25.0, 0.25) == good and store.records[-1].hit


def test_flipped_bytes_inside_an_entry_are_never_served(tmp_path, caplog, monkeypatch):
    """Bit rot in the array data of an entry (unpicklable or not) is caught by the entry's HMAC:
    one warning, the stage recomputed, the same result as before."""
    import numpy as np

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    store = cache.Cache(True, str(tmp_path / "c"))
    good = store.run("arr", np.linspace, 0.0, 1.0, 4096)
    (pkl,) = (tmp_path / "c" / "arr").glob("*.pkl")
    data = bytearray(pkl.read_bytes())
    mid = len(data) // 2  # inside the float64 buffer, far from the pickle's opcodes
    data[mid : mid + 64] = bytes(b ^ 0xFF for b in data[mid : mid + 64])
    pkl.write_bytes(bytes(data))
    assert joblib.load(io.BytesIO(bytes(data).partition(b"\n")[2])).get("result") is not None  # still unpickles
    with caplog.at_level("WARNING", logger="pipeline"):
        again = store.run("arr", np.linspace, 0.0, 1.0, 4096)
    assert not store.records[-1].hit and np.array_equal(again, good)
    (warning,) = [r for r in caplog.records if r.levelname == "WARNING"]
    assert "HMAC does not match" in warning.getMessage()


@pytest.mark.parametrize("fault", ["full", "read-only"])
def test_a_cache_that_cannot_take_an_entry_is_skipped_with_one_warning(tmp_path, caplog, monkeypatch, fault):
    import os

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    store = cache.Cache(True, str(tmp_path / "c"))
    if fault == "full":

        def no_space(*_a, **_k):
            raise OSError(errno.ENOSPC, "No space left on device")

        monkeypatch.setattr(os, "replace", no_space)
    else:
        (tmp_path / "c").mkdir()
        (tmp_path / "c").chmod(0o500)
        if os.access(tmp_path / "c", os.W_OK):  # root ignores the mode: fail the mkdir instead

            def read_only(*_a, **_k):
                raise OSError(errno.EROFS, "Read-only file system")

            monkeypatch.setattr(cache.tempfile, "mkstemp", read_only)
    with caplog.at_level("WARNING", logger="pipeline"):
        assert store.run("json", json.dumps, [1, 2]) == "[1, 2]"
    (warning,) = [r for r in caplog.records if r.levelname == "WARNING"]
    assert "not written" in warning.getMessage()
    assert not list((tmp_path / "c").rglob("*.tmp")) and not list((tmp_path / "c").rglob("*.pkl"))


def test_a_read_only_cache_serves_its_hits_and_takes_nothing(tmp_path, caplog, monkeypatch):
    """An existing cache folder the user may read but not write: one warning, hits served, no entry
    written; a cache path that is a file stays a one-line error."""
    import tempfile

    from config.errors import UserError
    from reports import io as rio

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    d = tmp_path / "shared"
    cache.Cache(True, str(d)).run("json", json.dumps, [1, 2])  # a colleague's entry
    before = sorted(p.name for p in d.rglob("*"))

    def read_only(*_a, **_k):
        raise OSError(errno.EROFS, "Read-only file system")

    monkeypatch.setattr(rio.tempfile, "TemporaryFile", read_only)
    monkeypatch.setattr(tempfile, "mkstemp", read_only)
    monkeypatch.setattr(cache, "_READ_ONLY", set())
    with caplog.at_level("WARNING", logger="pipeline"):
        assert cache.usable_dir(str(d)) == d.resolve()
        cache.usable_dir(str(d))  # a second stage of the same process: no second warning
        store = cache.Cache(True, str(d))
        assert store.run("json", json.dumps, [1, 2]) == "[1, 2]" and store.records[-1].hit
        assert store.run("json", json.dumps, [3]) == "[3]" and not store.records[-1].hit
    (warning,) = [r for r in caplog.records if r.levelname == "WARNING"]
    assert "read-only" in warning.getMessage()
    assert sorted(p.name for p in d.rglob("*")) == before
    (tmp_path / "file").write_text("x")
    with pytest.raises(UserError, match="is a file; expected a folder"):
        cache.usable_dir(str(tmp_path / "file"))
    with pytest.raises(UserError, match="cannot write into"):
        cache.usable_dir(str(tmp_path / "missing" / "deeper"))  # made now, then not writable: no one's cache


def _log(run_dir):
    return {s["stage"]: s["cache"] for s in json.loads((run_dir / "run_log.json").read_text())["stages"]}


def test_cost_sweep_recomputes_only_the_score(tmp_path_factory, monkeypatch):
    shared = tmp_path_factory.mktemp("shared_cache")
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(shared))
    a, _ = run_pipeline(tmp_path_factory, "w1", "solver=daidalus_bands", "cost.w_rank=0.1", keep_cache=True)
    b, mb = run_pipeline(tmp_path_factory, "w2", "solver=daidalus_bands", "cost.w_rank=0.2", keep_cache=True)
    log = _log(b)
    for stage in ("simulate", "detect", "bands", "resolve", "recover"):
        assert log[stage] == "hit", (stage, log)
    assert log["score"] == "computed" and log["score:variants"] == "computed"
    assert [s["stage"] for s in mb["stages"]] == [
        "simulate",
        "detect",
        "bands",
        "resolve",
        "recover",
        "score",
        "score:variants",
        "recover:offsets",
        "plot",
    ]
    c, _ = run_pipeline(tmp_path_factory, "w3", "solver=daidalus_bands", "cost.w_rank=0.2", keep_cache=True)
    assert set(_log(c).values()) == {"hit"}  # figures included


def test_inputs_are_keyed_by_value_not_by_layout_or_sharing():
    """An array with odd strides on a size-1 axis, or an object shared between two inputs (as a
    computed stage hands it on) keys like its plain, unshared copy loaded from the cache."""
    import copy

    import numpy as np
    from numpy.lib.stride_tricks import as_strided

    from models.air.flight import plan

    store = cache.Cache(False, None)
    base = np.arange(3.0)
    odd = as_strided(base, shape=(3, 1), strides=(8, 4096))
    assert store.key("s", plan.FlightPlans, (odd,), {}) == store.key("s", plan.FlightPlans, (base.reshape(3, 1),), {})
    shared = (np.ones(4), "x")
    a, b = {"attempts": shared}, [shared]
    assert store.key("s", plan.FlightPlans, (a, b), {}) == store.key(
        "s", plan.FlightPlans, (copy.deepcopy(a), copy.deepcopy(b)), {}
    )
    assert store.key("s", plan.FlightPlans, (a, b), {}) != store.key("s", plan.FlightPlans, (b, a), {})


def test_a_deferred_stage_has_the_function_s_key_and_imports_nothing_until_called(tmp_path):
    from stages.deferred import Deferred

    store = cache.Cache(True, str(tmp_path))
    fn = Deferred("json", "dumps")
    assert store.key("x", fn, ([1, 2],), {}) == store.key("x", json.dumps, ([1, 2],), {})
    assert fn([1, 2]) == "[1, 2]"
    # importing a chain leaves matplotlib out (a warm run takes its figures from the cache); its
    # deferred plot stage keys like the plot function itself
    code = f"""
import sys; sys.path.insert(0, {str(ROOT)!r})
from pipeline.cache import store as cache
from stages.air import chain
assert 'matplotlib' not in sys.modules, 'the air chain imports matplotlib'
from stages.air import plot
store = cache.Cache(True, {str(tmp_path)!r})
assert store.key('plot', chain.PLOT, (1,), {{}}) == store.key('plot', plot.render, (1,), {{}})
"""
    subprocess.run([sys.executable, "-c", code], check=True)


def test_a_forged_entry_is_never_unpickled(tmp_path, caplog, monkeypatch):
    """A pickle whose ``__reduce__`` runs code, with a valid SHA-256 header (the old format) or signed
    with another user's key: nothing runs, one warning, the stage recomputed."""
    import numpy as np

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    store = cache.Cache(True, str(tmp_path / "c"))
    good = store.run("arr", np.linspace, 0.0, 1.0, 16)
    (pkl,) = (tmp_path / "c" / "arr").glob("*.pkl")
    marker = tmp_path / "ran"

    class Evil:
        def __reduce__(self):
            return (open, (str(marker), "w"))

    buf = io.BytesIO()
    joblib.dump({"key": pkl.stem, "result": Evil()}, buf)
    payload = buf.getvalue()
    other = tmp_path / "other.key"
    other.write_text("ab" * 32)
    other.chmod(0o600)
    with monkeypatch.context() as m:
        m.setenv("DAA_CACHE_KEY_FILE", str(other))
        foreign = cache.signature(payload)
    for head in (b"daa-cache-v2 sha256=" + hashlib.sha256(payload).hexdigest().encode(), cache.MAGIC + foreign):
        pkl.write_bytes(head + b"\n" + payload)
        caplog.clear()
        with caplog.at_level("WARNING", logger="pipeline"):
            again = store.run("arr", np.linspace, 0.0, 1.0, 16)
        assert not marker.exists()  # the forged pickle never ran
        assert np.array_equal(again, good) and not store.records[-1].hit
        assert len([r for r in caplog.records if r.levelname == "WARNING"]) == 1
    assert oct(cache.key_file().stat().st_mode & 0o777) == "0o600"


@pytest.mark.parametrize(
    "case",
    ["mode_644", "mode_666", "symlink", "open_folder", "folder", "below_a_file", "binary", "dev_zero", "fifo", "huge"],
)
def test_a_cache_key_others_could_read_or_that_cannot_be_used_is_refused_naming_it(tmp_path, monkeypatch, caplog, case):
    """Anyone who can read the key can sign entries that run code when loaded: a key readable by
    others, a link, a key in a folder others may write, or one that is not a small text file is not
    used; the run goes on uncached with one warning that names the key, and nothing is stored."""
    import os

    import numpy as np

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    home = tmp_path / "keys"
    home.mkdir(mode=0o700)
    key = home / "cache.key"
    good = "cd" * 32 + "\n"
    if case in ("mode_644", "mode_666"):
        key.write_text(good)
        key.chmod(0o644 if case == "mode_644" else 0o666)
    elif case == "symlink":
        (home / "real.key").write_text(good)
        (home / "real.key").chmod(0o600)
        key.symlink_to(home / "real.key")
    elif case == "open_folder":
        home.chmod(0o777)
        key.write_text(good)
        key.chmod(0o600)
    elif case == "folder":
        key.mkdir()
    elif case == "below_a_file":
        (home / "file").write_text("x")
        key = home / "file" / "cache.key"
    elif case == "binary":
        key.write_bytes(b"\xff\xfe" * 40)
        key.chmod(0o600)
    elif case == "dev_zero":
        key = Path("/dev/zero")
    elif case == "fifo":
        os.mkfifo(key, 0o600)
    else:
        key.write_text("a" * 10_000_000)
        key.chmod(0o600)
    monkeypatch.setenv("DAA_CACHE_KEY_FILE", str(key))
    monkeypatch.setattr(cache, "_KEY_WARNED", set())
    store = cache.Cache(True, str(tmp_path / "c"))
    with caplog.at_level("WARNING", logger="pipeline"):
        out = store.run("arr", np.linspace, 0.0, 1.0, 16)
        store.run("arr", np.linspace, 0.0, 1.0, 16)
    assert np.array_equal(out, np.linspace(0.0, 1.0, 16)) and not store.records[-1].hit
    warned = [r.getMessage() for r in caplog.records if r.levelname == "WARNING"]
    assert len(warned) == 1 and str(key) in warned[0] and "uncached" in warned[0], warned
    assert not list((tmp_path / "c").rglob("*.pkl"))
    if case == "open_folder":
        home.chmod(0o700)


def test_a_relative_xdg_config_home_is_ignored(tmp_path, monkeypatch):
    """XDG_CONFIG_HOME only when absolute (the XDG spec): a relative one gave each working folder its own key."""
    monkeypatch.delenv("DAA_CACHE_KEY_FILE", raising=False)
    monkeypatch.setenv("XDG_CONFIG_HOME", "rel/config")
    monkeypatch.chdir(tmp_path)
    assert cache.key_file() == Path.home() / ".config" / "daa-workbench" / "cache.key"
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "abs"))
    assert cache.key_file() == tmp_path / "abs" / "daa-workbench" / "cache.key"


def test_a_usable_key_is_made_with_mode_600_and_serves_hits(tmp_path, monkeypatch):
    import numpy as np

    monkeypatch.delenv("PIPELINE_CACHE_DIR", raising=False)
    monkeypatch.setenv("DAA_CACHE_KEY_FILE", str(tmp_path / "new" / "cache.key"))
    store = cache.Cache(True, str(tmp_path / "c"))
    store.run("arr", np.linspace, 0.0, 1.0, 16)
    store.run("arr", np.linspace, 0.0, 1.0, 16)
    assert store.records[-1].hit
    assert oct((tmp_path / "new" / "cache.key").stat().st_mode & 0o777) == "0o600"
    assert oct((tmp_path / "new").stat().st_mode & 0o777) == "0o700"
