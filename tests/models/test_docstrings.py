"""Every public function of ``models/`` states its Parameters and Returns (NumPy sections, units inside)."""

import ast
from pathlib import Path

MODELS = Path(__file__).resolve().parents[2] / "models"


def lacking_sections(source: str, name: str = "<source>") -> list[str]:
    """Module-level public functions whose docstring lacks a Parameters section (when they take
    arguments) or a Returns / Yields section (unless annotated ``-> None``)."""
    out = []
    for f in ast.parse(source).body:
        if not isinstance(f, ast.FunctionDef) or f.name.startswith("_"):
            continue
        doc = ast.get_docstring(f) or ""
        args = [a for a in f.args.args + f.args.kwonlyargs if a.arg not in ("self", "cls")]
        has_params = not args or "Parameters\n---" in doc
        none = f.returns is not None and ast.unparse(f.returns) == "None"
        has_returns = none or "Returns\n---" in doc or "Yields\n---" in doc
        if not (has_params and has_returns):
            out.append(f"{name}:{f.lineno} {f.name}")
    return out


def test_every_public_function_of_models_has_numpy_sections():
    files = sorted(MODELS.rglob("*.py"))
    bad = [m for p in files for m in lacking_sections(p.read_text(), str(p.relative_to(MODELS.parent)))]
    assert bad == [], f"{len(bad)} functions without Parameters / Returns, e.g. {bad[:5]}"
    assert len(files) > 60


def test_the_check_finds_a_missing_section():
    src = (
        'def f(x):\n    """Doc.\n\n    Parameters\n    ----------\n    x : float\n        A value.\n    """\n'
        'def g() -> None:\n    """Nothing to return."""\n'
        'def _h(x):\n    """Private."""\n'
    )
    assert lacking_sections(src) == ["<source>:1 f"]
