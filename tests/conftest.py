import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
ORACLE = SHARED / "oracle" / "daidalus"
sys.path.insert(0, str(ROOT))


def pytest_configure(config):
    os.environ.setdefault("MPLBACKEND", "Agg")


@pytest.fixture(scope="session")
def oracle_dir():
    if not ORACLE.is_dir():
        pytest.skip("shared/oracle not present beside the checkout")
    return ORACLE


@pytest.fixture()
def cache_env(tmp_path, monkeypatch):
    """Isolated stage cache for a test."""
    d = tmp_path / "cache"
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(d))
    return d
