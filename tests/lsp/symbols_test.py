"""Document symbols: every item with its kind and type, struct fields and integrator
functions as children."""

from lsprotocol import types as lsp

from session import Session, run

SOURCE = """import stdlib.path.strategies;

const half = 0.5;

struct Lobe {
    weight: float,
    index: int,
}

strategy coin() -> float {
    return uniform();
}

integrator direct_only() {
    fn pixel(x: int, y: int) -> rgb {
        var cam = Path();
        cam.append(sensor_position);
        cam.append(sensor_direction, x, y);
        cam.sample();
        return integrand(cam) / cam.pdf();
    }
}
"""


async def test(aethc, workspace):
    async with Session(aethc, workspace) as s:
        diagnostics = await s.open("symbols.aeth", SOURCE)
        assert [d for d in diagnostics if d.severity == lsp.DiagnosticSeverity.Error] == [], diagnostics
        symbols = await s.symbols("symbols.aeth")
        by_name = {x.name: x for x in symbols}
        assert list(by_name) == ["half", "Lobe", "coin", "direct_only"], list(by_name)
        assert by_name["half"].kind == lsp.SymbolKind.Constant
        assert by_name["half"].detail == "float"
        assert by_name["Lobe"].kind == lsp.SymbolKind.Struct
        assert [(f.name, f.detail) for f in by_name["Lobe"].children] == [("weight", "float"), ("index", "int")]
        assert by_name["coin"].kind == lsp.SymbolKind.Function
        assert by_name["coin"].detail == "strategy() -> float"
        assert by_name["coin"].selection_range.start.line == 9
        assert [c.name for c in by_name["direct_only"].children] == ["pixel"]
        assert by_name["direct_only"].range.end.line == 21


run(test)
