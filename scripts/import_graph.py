"""The project's import graph: every import of every module, those inside functions included.

    python scripts/import_graph.py [--out docs/figures]

writes ``architecture.svg`` (the layers, their sub-packages as boxes and the imports between them as
arrows, width by count) and ``architecture_edges.csv`` (the same edges as numbers) into ``--out``.
``tests/pipeline/test_import_graph.py`` checks the rules on this graph and that the committed CSV,
written with the figure, is today's: an import that changes the picture fails the test until the
figure is drawn again.
"""

from __future__ import annotations

import argparse
import ast
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LAYERS = {"models": 0, "config": 1, "formats": 2, "reports": 3, "stages": 4, "pipeline": 5, "hydra_plugins": 5}
TOP = tuple(LAYERS)


def module_of(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def imports(path: Path) -> set[str]:
    """Every project module ``path`` imports (``from a import b``: ``a.b`` too, kept when a module)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out |= {f"{node.module}.{a.name}" for a in node.names}
    return {m for m in out if m.split(".")[0] in TOP}


def graph() -> dict[str, set[str]]:
    """``{module: the project modules it imports}`` over every module of the layered packages."""
    mods = {module_of(p): p for top in TOP for p in (ROOT / top).rglob("*.py")}
    return {m: {i for i in imports(p) if i in mods and i != m} for m, p in mods.items()}


# The families of each package, lowest first: a family may import only the families of the rows below
# its own (tests/pipeline/test_import_graph.py).  A family is a folder (``models.air.bands``, ``config.air``,
# ``pipeline.studies``) or a module directly in its package (``config.checks``, ``pipeline.run``);
# ``models`` is the package's own modules (units, geo, fork_pool) and its numba cache set-up.
FAMILIES = {
    "models": [
        ["models"],
        ["models.air.flight", "models.air.wellclear", "models.air.tcas", "models.ground", "models.sea"],
        ["models.air.surveillance", "models.air.bands"],
        ["models.air.resolution", "models.air.traffic", "models.air.safety"],
    ],
    "config": [
        ["config.errors"],
        ["config.checks"],
        ["config.air", "config.resolvers", "config.ground", "config.sea", "config.surveillance"],
        ["config.traffic", "config.safety"],
        ["config.budget"],
        ["config.experiment"],
    ],
    "pipeline": [
        [
            "pipeline.sweeper_name",
            "pipeline.parent_watch",
            "pipeline.compile_progress",
            "pipeline.job_pickle",
            "pipeline.run_dirs",
            "pipeline.describe",
            "pipeline.cache",
        ],
        ["pipeline.compose"],
        ["pipeline.replay", "pipeline.encounters"],  # compile_ahead builds its canned encounter from replay's inputs
        ["pipeline.compile_ahead", "pipeline.aggregate"],
        ["pipeline.run"],
        ["pipeline.app", "pipeline.studies"],
        ["pipeline.rerun"],
    ],
}


def family_of(module: str) -> str:
    """The family of a module of a package in :data:`FAMILIES`: its folder below ``models/air`` or the
    package (``models.air.bands``, ``models.ground``, ``config.safety``, ``pipeline.cache``), else the
    module directly in the package (``config.checks``); ``models`` for models' own modules."""
    parts = module.split(".")
    if parts[0] == "models":
        if len(parts) > 2 and parts[1] == "air" and (ROOT / "models" / "air" / parts[2]).is_dir():
            return ".".join(parts[:3])
        if len(parts) > 1 and (ROOT / "models" / parts[1]).is_dir() and parts[1] != "air":
            return ".".join(parts[:2])
        return "models"
    return ".".join(parts[:2])


def family_rank(family: str) -> int | None:
    """The row of ``family`` in its package's :data:`FAMILIES` (0 lowest); None when not listed."""
    for rank, row in enumerate(FAMILIES.get(family.split(".")[0], [])):
        if family in row:
            return rank
    return None


def is_package(module: str) -> bool:
    return (ROOT / module.replace(".", "/") / "__init__.py").is_file()


def family_violations(g: dict[str, set[str]]) -> list[tuple[str, str]]:
    """Every import (importer, imported) inside one package of :data:`FAMILIES` whose imported family is
    not in a row below the importer's, or whose family is not listed; a folder's ``__init__`` (imported
    with each of its modules) aside."""
    bad = []
    for m, deps in g.items():
        top = m.split(".")[0]
        if top not in FAMILIES:
            continue
        for d in deps:
            if d.split(".")[0] != top or is_package(d):
                continue
            a, b = family_of(m), family_of(d)
            if a == b:
                continue
            ra, rb = family_rank(a), family_rank(b)
            if ra is None or rb is None or rb >= ra:
                bad.append((m, d))
    return sorted(bad)


def group_of(module: str) -> str:
    """The box a module is drawn in: the families of ``models`` (``models.air.bands``, ``models.sea``,
    ...), the kinds of ``stages`` (``stages.sea``), else the package (``config``, ``pipeline``)."""
    parts = module.split(".")
    if parts[0] == "models":
        return family_of(module)
    if parts[0] == "stages" and len(parts) > 2:
        return ".".join(parts[:2])
    if parts[0] == "stages" and len(parts) == 2 and (ROOT / parts[0] / parts[1]).is_dir():
        return module
    return parts[0]


def group_edges(g: dict[str, set[str]]) -> tuple[Counter, Counter]:
    """(module count per box, import count per (importer box, imported box)), within-box imports aside."""
    sizes = Counter(group_of(m) for m in g)
    edges = Counter((group_of(m), group_of(i)) for m, deps in g.items() for i in deps if group_of(m) != group_of(i))
    return sizes, edges


def edges_csv(sizes: Counter, edges: Counter) -> str:
    rows = ["from,to,imports"] + [f"{a},{b},{n}" for (a, b), n in sorted(edges.items())]
    rows += [f"{box},,{n} modules" for box, n in sorted(sizes.items())]
    return "\n".join(rows) + "\n"


def draw(sizes: Counter, edges: Counter, path: Path) -> None:
    """The layered figure: one row per layer (the driver on top, the mathematics at the bottom)."""
    import matplotlib

    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "architecture"  # ids from a fixed salt: the same graph, the same bytes
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

    # one row per layer, the models' families in rows of their own by rank (lowest at the bottom)
    model_rows = len(FAMILIES["models"])
    rows: dict[float, list[str]] = {}
    for box in sorted(sizes):
        layer = LAYERS[box.split(".")[0]]
        y = 0.6 + family_rank(box) * 1.0 if layer == 0 else 0.6 + (model_rows - 1) * 1.0 + layer * 1.25
        rows.setdefault(y, []).append(box)
    width, height = 13.0, 9.5
    fig, ax = plt.subplots(figsize=(width, height))
    pos, bw, bh = {}, 1.75, 0.52
    for y, boxes in rows.items():
        for k, box in enumerate(boxes):
            pos[box] = ((k + 1) * width / (len(boxes) + 1), y)
    top = max(edges.values()) if edges else 1
    for (a, b), n in sorted(edges.items(), key=lambda e: (e[1], e[0])):
        (xa, ya), (xb, yb) = pos[a], pos[b]
        same = ya == yb
        lean = max(-0.4, min(0.4, 0.12 * (xb - xa))) * bw  # ends spread along the box edges, not one point
        arrow = FancyArrowPatch(
            (xa + lean, ya - (0 if same else bh / 2)),
            (xb - lean, yb + (0 if same else bh / 2)),
            arrowstyle="-|>",
            mutation_scale=9,
            linewidth=0.4 + 2.6 * n / top,
            color="#c0392b" if LAYERS[b.split(".")[0]] > LAYERS[a.split(".")[0]] else "#5d6d7e",
            alpha=0.55,
            connectionstyle="arc3,rad=0.25" if same else "arc3,rad=0.0",
            shrinkA=2,
            shrinkB=2,
            zorder=1,
        )
        ax.add_patch(arrow)
    colours = {0: "#d6eaf8", 1: "#fdebd0", 2: "#e8daef", 3: "#d5f5e3", 4: "#fcf3cf", 5: "#f5b7b1"}
    for box, (x, y) in pos.items():
        layer = LAYERS[box.split(".")[0]]
        ax.add_patch(
            FancyBboxPatch(
                (x - bw / 2, y - bh / 2),
                bw,
                bh,
                boxstyle="round,pad=0.02",
                facecolor=colours[layer],
                edgecolor="#34495e",
                zorder=2,
            )
        )
        ax.text(x, y + 0.07, box, ha="center", va="center", fontsize=8, fontweight="bold", zorder=3)
        ax.text(x, y - 0.13, f"{sizes[box]} modules", ha="center", va="center", fontsize=7, zorder=3)
    for layer, name in enumerate(("models", "config", "formats", "reports", "stages", "drivers")):
        y = 0.6 + (model_rows - 1) * 1.0 + layer * 1.25
        ax.text(0.05, y, name, ha="left", va="center", fontsize=8, color="#566573", style="italic")
    ax.set_xlim(0, width)
    ax.set_ylim(0, 0.6 + (model_rows - 1) * 1.0 + 5 * 1.25 + 0.7)
    ax.axis("off")
    n_imports = sum(edges.values())
    ax.set_title(
        f"Imports between the project's packages ({sum(sizes.values())} modules, {n_imports} imports between "
        "boxes;\nan arrow points from the importer to the imported, width by count; red would be an upward import)",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})  # no timestamp: the same graph gives the same bytes
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/import_graph.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures"), help="folder for the figure and its CSV")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    sizes, edges = group_edges(graph())
    draw(sizes, edges, out / "architecture.svg")
    (out / "architecture_edges.csv").write_text(edges_csv(sizes, edges))
    print(f"architecture: {out / 'architecture.svg'} ({len(sizes)} boxes, {len(edges)} arrows)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
