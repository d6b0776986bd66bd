"""numba's kernel cache is versioned by the sources of every module that uses numba (models/__init__.py):
a change to a called kernel's module can no longer be served compiled from its old source."""

import os

import models


def test_the_cache_folder_changes_with_any_numba_module_and_only_with_them(tmp_path):
    (tmp_path / "air").mkdir()
    kern, caller, plain = tmp_path / "air" / "kern.py", tmp_path / "air" / "caller.py", tmp_path / "plain.py"
    kern.write_text("import numba\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\n")
    caller.write_text("import numba\nfrom air.kern import f\n@numba.njit(cache=True)\ndef g(x):\n    return f(x)\n")
    plain.write_text("X = 1\n")
    first = models.numba_sources_digest(tmp_path)
    plain.write_text("X = 2\n")  # no numba in it: the compiled kernels stay valid
    assert models.numba_sources_digest(tmp_path) == first
    kern.write_text(kern.read_text().replace("x + 1", "x + 2"))  # the callee's source: a new folder
    assert models.numba_sources_digest(tmp_path) != first


def test_this_process_uses_the_versioned_folder():
    from pathlib import Path

    import numba
    import pytest

    folder = os.environ.get("NUMBA_CACHE_DIR", "")
    if Path(folder).name != models.numba_sources_digest(Path(models.__file__).parent):
        pytest.skip("NUMBA_CACHE_DIR set by the user: theirs wins")
    assert numba.config.CACHE_DIR == folder and Path(folder).is_dir()
