"""Every config field is documented where it is declared (a string right after the field, which
mkdocstrings renders in docs/reference/config.md)."""

import ast
from pathlib import Path

CONFIG = Path(__file__).resolve().parents[2] / "config"


def fields(source: str):
    """(class, field, line, documented) of every public annotated class attribute (ClassVar aside);
    documented: a string literal follows it."""
    for cls in (n for n in ast.walk(ast.parse(source)) if isinstance(n, ast.ClassDef)):
        for i, stmt in enumerate(cls.body):
            if not (isinstance(stmt, ast.AnnAssign) and isinstance(stmt.target, ast.Name)):
                continue
            if stmt.target.id.startswith("_") or "ClassVar" in ast.unparse(stmt.annotation):
                continue
            nxt = cls.body[i + 1] if i + 1 < len(cls.body) else None
            doc = isinstance(nxt, ast.Expr) and isinstance(nxt.value, ast.Constant) and isinstance(nxt.value.value, str)
            yield cls.name, stmt.target.id, stmt.lineno, doc


def test_every_config_field_has_a_docstring():
    found = [(p, *f) for p in sorted(CONFIG.rglob("*.py")) for f in fields(p.read_text())]
    missing = [f"{p.relative_to(CONFIG.parent)}:{line} {c}.{name}" for p, c, name, line, doc in found if not doc]
    assert missing == [], f"{len(missing)} undocumented fields, e.g. {missing[:5]}"
    assert len(found) > 500  # the schemas were read


def test_the_check_finds_an_undocumented_field():
    src = 'class A:\n    x: int = 0\n    """documented"""\n    y: float = 1.0\n    z: str = ""\n    """doc"""\n'
    assert [(c, n, line) for c, n, line, doc in fields(src) if not doc] == [("A", "y", 4)]
