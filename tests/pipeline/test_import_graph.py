"""Imports point down: models <- config <- formats <- reports <- stages <- pipeline / hydra_plugins; inside
models/, config/ and pipeline/ each family (a folder, or a module directly in the package) imports only
the families below it (scripts/import_graph.FAMILIES); no two modules of pipeline/ and hydra_plugins/
import each other in a circle -- every import counted, those inside functions too (docs/architecture.md)."""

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


def test_each_family_imports_only_the_families_below_it():
    assert import_graph.family_violations(_graph()) == []


def test_every_family_is_placed_in_a_row():
    """A new folder or module of models/, config/ or pipeline/ must be given its row."""
    g = _graph()
    families = {import_graph.family_of(m) for m in g if m.split(".")[0] in import_graph.FAMILIES}
    families -= {m for m in g if m.count(".") == 0}  # the packages themselves
    assert {f for f in families if import_graph.family_rank(f) is None} == set()


def test_the_family_check_finds_an_upward_and_a_sideways_import():
    """The check can fail: bands importing safety (a row above), traffic importing safety (the same
    row) and an unlisted family are each reported; bands importing wellclear (below) is not."""
    g = {
        "models.air.bands.solver": {"models.air.safety.flights", "models.air.wellclear.dwc"},
        "models.air.traffic.sim": {"models.air.safety.outcomes"},
        "config.checks": {"config.nowhere"},
    }
    assert import_graph.family_violations(g) == [
        ("config.checks", "config.nowhere"),
        ("models.air.bands.solver", "models.air.safety.flights"),
        ("models.air.traffic.sim", "models.air.safety.outcomes"),
    ]


def test_the_sweeper_is_named_where_the_driver_reads_it():
    """pipeline.sweeper_name.TARGET is the class Hydra builds for hydra/sweeper=validating."""
    from hydra.utils import get_class

    from hydra_plugins.daa_workbench.sweeper import ValidatingSweeper
    from pipeline.sweeper_name import TARGET

    assert get_class(TARGET) is ValidatingSweeper


def test_the_driver_the_sweep_tools_and_the_sweeper_import_in_one_direction():
    g = _graph()
    assert not [
        (m, i) for m, deps in g.items() if m.startswith("pipeline.") for i in deps if i.startswith("hydra_plugins")
    ]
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
    moved[("models.air.bands", "stages.air")] += 1  # the check can fail: one more import, another CSV
    assert import_graph.edges_csv(sizes, moved) != committed


def test_the_api_reference_lists_every_module_by_family(tmp_path, monkeypatch):
    """docs/reference/*.md are what scripts/api_reference.py writes from today's tree; the check fails
    on a page that is missing or stale."""
    from scripts import api_reference

    assert api_reference.main(["--check"]) == 0, "run: python scripts/api_reference.py"
    text = "".join(api_reference.page(t, f) for t, f in api_reference.PAGES.values())
    for folder in ("models/air", "models/ground", "models/sea", "config", "formats"):
        for p in (ROOT / folder).rglob("*.py"):
            if p.name != "__init__.py":
                assert f"::: {'.'.join(p.relative_to(ROOT).with_suffix('').parts)}\n" in text, p
    monkeypatch.setattr(api_reference, "OUT", tmp_path)
    assert api_reference.main(["--check"]) == 1
