"""The refused-input cases of the tests, run as a user runs them, with the line each prints now.

    python scripts/reliability_cases.py [--out docs/results/generated/reliability_cases.md]

Reads the tests' tables of refused inputs (``tests/configs/test_config.py`` BAD,
``tests/pipeline/test_reliability.py`` REFUSED, ``tests/pipeline/test_hostile_input.py``
CONFIG_REFUSED), runs ``python run.py OVERRIDES`` for each in a temporary folder and writes one
Markdown row per case: the overrides, the exit status and the one line printed.  The reliability
page includes the file; ``tests/pipeline/test_reliability.py`` checks that it lists exactly the
tables' cases and that each printed line holds the words its test expects.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "results" / "generated" / "reliability_cases.md"
sys.path.insert(0, str(ROOT))


def tables() -> dict[str, list]:
    """{test file: its (overrides, words) rows}."""
    from tests.configs import test_config
    from tests.pipeline import test_hostile_input, test_reliability

    return {
        "tests/configs/test_config.py": test_config.BAD,
        "tests/pipeline/test_reliability.py": test_reliability.REFUSED,
        "tests/pipeline/test_hostile_input.py": test_hostile_input.CONFIG_REFUSED,
    }


TESTS_OUT = ROOT / "docs" / "results" / "generated" / "reliability_tests.md"
# the hostile-input tests that are not run.py overrides (outputs, model files, the cache key, sweeps,
# studies, the fields that must act): one row each, from the test's own name and docstring
TEST_FILES = (
    "tests/pipeline/test_hostile_input.py",
    "tests/pipeline/test_cache.py",
    "tests/pipeline/test_reliability.py",
    "tests/configs/test_fields_act.py",
)
TEST_WORDS = ("refused", "one_line", "untouched", "uncached", "ignored", "acts", "fail", "stops", "twice")


def hostile_tests() -> list[tuple[str, str, str]]:
    """(file, test, its docstring's first sentence) of every test in TEST_FILES whose name says it
    refuses or stops something and that has a docstring."""
    import ast

    rows = []
    for rel in TEST_FILES:
        tree = ast.parse((ROOT / rel).read_text())
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
                doc = ast.get_docstring(node)
                if (
                    doc
                    and any(w in node.name for w in TEST_WORDS)
                    and not node.name.startswith("test_the_reliability_page")
                ):
                    first = " ".join(doc.split("\n\n")[0].split())
                    rows.append((Path(rel).name, node.name, first))
    return rows


def tests_table() -> str:
    rows = hostile_tests()
    lines = ["| test file | test | what it holds |", "|---|---|---|"]
    lines += [f"| `{f}` | `{name}` | {_cell(doc)} |" for f, name, doc in rows]
    return (
        f"Written by `python scripts/reliability_cases.py`: the {len(rows)} hostile-input tests that are not "
        "`run.py` overrides, each with its docstring.\n\n" + "\n".join(lines) + "\n"
    )


def case_key(overrides) -> str:
    return " ".join(overrides)


def run_case(overrides, tmp: Path) -> tuple[int, str]:
    """(exit status, the first ``error:`` line, or the last line of stderr) of ``run.py OVERRIDES``."""
    user_conf = tmp / "user_conf" / "scenario"  # the test's own config dir of a misspelt scenario
    user_conf.mkdir(parents=True, exist_ok=True)
    (user_conf / "typo.yaml").write_text("name: typo\naircrafts: []\n")
    args = [o.replace("{user_conf}", str(user_conf.parent)) for o in overrides]
    flags = args[:2] if args and args[0].startswith("--") else []
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp / "cache"), "MPLBACKEND": "Agg"}
    env.pop("HYDRA_FULL_ERROR", None)
    cmd = [sys.executable, str(ROOT / "run.py"), *flags, f"hydra.run.dir={tmp / 'run'}", *args[len(flags) :]]
    done = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True, timeout=600)
    lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error: ")]
    tail = [ln for ln in done.stderr.splitlines() if ln.strip()]
    return done.returncode, (lines[0] if lines else (tail[-1] if tail else "")).replace(str(tmp), "TMP")


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/reliability_cases.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--tests-out", default=str(TESTS_OUT))
    ap.add_argument("--tests-only", action="store_true", help="only the table of tests (no run.py cases)")
    args = ap.parse_args(argv)
    _write(Path(args.tests_out), tests_table())
    if args.tests_only:
        print(f"reliability tests: {args.tests_out}")
        return 0
    from tqdm import tqdm

    rows = ["| test table | `python run.py …` | exit | the line printed |", "|---|---|---|---|"]
    cases = [(src, o) for src, table in tables().items() for o, _ in table]
    for src, overrides in tqdm(cases, desc="refused inputs", unit="case", disable=None):
        with tempfile.TemporaryDirectory() as tmp:
            code, line = run_case(overrides, Path(tmp))
        rows.append(f"| `{Path(src).name}` | `{_cell(case_key(overrides))}` | {code} | {_cell(line)} |")
    text = (
        f"Written by `python scripts/reliability_cases.py`: every refused input of the tests' tables "
        f"({len(cases)} cases), run as a user runs it.\n\n" + "\n".join(rows) + "\n"
    )
    _write(Path(args.out), text)
    print(f"reliability cases: {args.out} ({len(cases)} cases)")
    return 0


def _write(out: Path, text: str) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp_out = out.with_suffix(".tmp")
    tmp_out.write_text(text)
    tmp_out.replace(out)


if __name__ == "__main__":
    sys.exit(main())
