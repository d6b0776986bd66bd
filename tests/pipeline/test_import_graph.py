"""Imports point down: models <- config <- formats <- reports <- stages <- pipeline / hydra_plugins, and
no two modules of pipeline/ and hydra_plugins/ import each other in a circle -- every import counted,
those inside functions too (docs/architecture.md)."""

import ast

from tests.conftest import ROOT

LAYERS = {"models": 0, "config": 1, "formats": 2, "reports": 3, "stages": 4, "pipeline": 5, "hydra_plugins": 5}
TOP = ("models", "config", "formats", "reports", "stages", "pipeline", "hydra_plugins")


def _module_of(path):
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path):
    """Every project module ``path`` imports (``from a import b``: ``a.b`` when that is a module)."""
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out |= {f"{node.module}.{a.name}" for a in node.names}
    return {m for m in out if m.split(".")[0] in TOP}


def _graph():
    files = [p for top in TOP for p in (ROOT / top).rglob("*.py")]
    mods = {_module_of(p): p for p in files}
    return {m: {i for i in _imports(p) if i in mods and i != m} for m, p in mods.items()}


def test_no_layer_imports_a_layer_above_it():
    bad = [(m, i) for m, deps in _graph().items() for i in deps if LAYERS[i.split(".")[0]] > LAYERS[m.split(".")[0]]]
    assert not bad, bad


def _cycles(graph, nodes):
    """The strongly connected groups of more than one module among ``nodes`` (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in nodes:
                continue
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def test_the_driver_the_sweep_tools_and_the_sweeper_import_in_one_direction():
    g = _graph()
    nodes = {m for m in g if m.split(".")[0] in ("pipeline", "hydra_plugins")}
    assert _cycles(g, nodes) == []


def test_the_cycle_check_finds_a_cycle():
    """The check can fail: a graph with a circle through three modules is reported."""
    g = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert _cycles(g, set(g)) == [["a", "b", "c"]]
