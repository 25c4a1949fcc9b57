"""Hover shows a name's kind and type; on a strategy, its doc comment and the density and
measure the compiler derives (what `aethc explain` prints)."""

from session import Session, position_of, run

SOURCE = """/// Points uniform on the unit disk, by the square root of a uniform radius.
strategy disk_point() -> vec2 {
    let u = uniform2();
    let r = sqrt(u.x);
    let phi = 2 * pi * u.y;
    return vec2(r * cos(phi), r * sin(phi));
}

strategy tangled() -> float {
    let u = uniform();
    return u + sin(u);
}
"""


def text_of(hover):
    assert hover is not None
    return hover.contents.value


async def test(aethc, workspace):
    async with Session(aethc, workspace) as s:
        assert await s.open("disk.aeth", SOURCE) == []

        strategy = text_of(await s.hover("disk.aeth", *position_of(SOURCE, "disk_point")))
        assert "strategy disk_point: strategy() -> vec2" in strategy, strategy
        assert "Points uniform on the unit disk" in strategy, strategy
        assert "measure    area" in strategy, strategy
        assert "density    1 / pi" in strategy, strategy

        local = text_of(await s.hover("disk.aeth", *position_of(SOURCE, "r * cos")))
        assert "r: float" in local, local
        vector = text_of(await s.hover("disk.aeth", *position_of(SOURCE, "u.x")))
        assert "u: vec2" in vector, vector

        # A strategy the inverter refuses says why instead of a density.
        refused = text_of(await s.hover("disk.aeth", *position_of(SOURCE, "tangled")))
        assert "cannot derive" in refused and "E0602" in refused, refused

        # Nothing named under the cursor: no hover.
        assert await s.hover("disk.aeth", *position_of(SOURCE, "    return vec2")) is None


run(test)
