"""Imports point down: models <- config <- formats <- reports <- stages <- pipeline / hydra_plugins, and
no two modules of pipeline/ and hydra_plugins/ import each other in a circle -- every import counted,
those inside functions too (docs/architecture.md)."""

from scripts import import_graph
from scripts.import_graph import LAYERS
from tests.conftest import ROOT


def _graph():
    return import_graph.graph()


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


def test_the_architecture_figure_is_drawn_from_todays_imports():
    """docs/figures/architecture.svg and its CSV are written together by scripts/import_graph.py: the
    committed CSV equals today's graph, so an import that changes the picture fails here until the
    figure is drawn again."""
    sizes, edges = import_graph.group_edges(_graph())
    committed = (ROOT / "docs" / "figures" / "architecture_edges.csv").read_text()
    assert committed == import_graph.edges_csv(sizes, edges), "run: python scripts/import_graph.py"
    assert (ROOT / "docs" / "figures" / "architecture.svg").stat().st_size > 10_000
    moved = edges.copy()
    moved[("models.air", "stages.air")] += 1  # the check can fail: one more import, another CSV
    assert import_graph.edges_csv(sizes, moved) != committed
