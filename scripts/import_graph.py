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
SPLIT = ("models", "stages")  # packages drawn by their sub-packages (models.air, stages.sea, ...)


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


def group_of(module: str) -> str:
    """The box a module is drawn in: ``models.air``, ``stages.sea``, ``config``, ... (a module directly
    in ``models/`` or ``stages/`` is in the box of the package itself)."""
    parts = module.split(".")
    if parts[0] in SPLIT and len(parts) > 2:
        return ".".join(parts[:2])
    if parts[0] in SPLIT and len(parts) == 2 and (ROOT / parts[0] / parts[1]).is_dir():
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

    rows: dict[int, list[str]] = {}
    for box in sorted(sizes):
        rows.setdefault(LAYERS[box.split(".")[0]], []).append(box)
    width, height = 12.0, 7.5
    fig, ax = plt.subplots(figsize=(width, height))
    pos, bw, bh = {}, 1.55, 0.52
    for layer, boxes in rows.items():
        y = 0.6 + layer * 1.25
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
        ax.text(x, y + 0.07, box, ha="center", va="center", fontsize=9, fontweight="bold", zorder=3)
        ax.text(x, y - 0.13, f"{sizes[box]} modules", ha="center", va="center", fontsize=7, zorder=3)
    for layer, name in enumerate(("models", "config", "formats", "reports", "stages", "drivers")):
        ax.text(0.05, 0.6 + layer * 1.25, name, ha="left", va="center", fontsize=8, color="#566573", style="italic")
    ax.set_xlim(0, width)
    ax.set_ylim(0, 0.6 + 5 * 1.25 + 0.7)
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
