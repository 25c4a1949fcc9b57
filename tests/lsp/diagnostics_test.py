"""Diagnostics are published on open and on change, as `aethc check` reports them: codes,
ranges, severities and related notes; fixing the text clears them."""

from lsprotocol import types as lsp

from session import Session, position_of, run

BROKEN = """strategy disk_point() -> vec2 {
    let u = uniform2();
    let r = sqrt(u.x);
    return vec2(r * cos(2 * pi * u.y), radius * sin(2 * pi * u.y));
}

fn twice(x: float) -> float { return 2 * x; }
fn twice(y: float) -> float { return y + y; }
"""

FIXED = BROKEN.replace("radius * sin", "r * sin").replace("fn twice(y", "fn thrice(y")


async def test(aethc, workspace):
    async with Session(aethc, workspace) as s:
        diagnostics = await s.open("broken.aeth", BROKEN)
        by_code = {d.code: d for d in diagnostics}
        assert set(by_code) == {"E0305", "E0301"}, [(d.code, d.message) for d in diagnostics]

        undeclared = by_code["E0305"]
        assert undeclared.severity == lsp.DiagnosticSeverity.Error
        assert undeclared.source == "aethc"
        assert "'radius'" in undeclared.message, undeclared.message
        line, character = position_of(BROKEN, "radius")
        assert (undeclared.range.start.line, undeclared.range.start.character) == (line, character)
        assert (undeclared.range.end.line, undeclared.range.end.character) == (line, character + 6)

        # The redefinition points at the first definition as related information.
        redefined = by_code["E0301"]
        assert redefined.range.start.line == 7, redefined.range
        notes = redefined.related_information or []
        assert any(n.location.range.start.line == 6 for n in notes), notes

        # The same text through didChange, then fixed: the diagnostics follow the text.
        assert len(await s.change("broken.aeth", BROKEN + "\n", version=2)) == 2
        assert await s.change("broken.aeth", FIXED, version=3) == []


run(test)
