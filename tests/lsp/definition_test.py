"""Go to definition: a strategy of an imported module opens that module at the strategy; the
import's path opens the module; a local goes to its binding."""

import pathlib
from urllib.parse import unquote, urlparse

from session import Session, position_of, run

SOURCE = """import stdlib.sampling.hemisphere;

strategy twice_cosine() -> vec3 {
    let wi = cosine_hemisphere();
    return wi;
}
"""


def single(locations):
    assert locations is not None
    if isinstance(locations, list):
        assert len(locations) == 1, locations
        return locations[0]
    return locations


async def test(aethc, workspace):
    async with Session(aethc, workspace) as s:
        assert await s.open("uses_import.aeth", SOURCE) == []

        target = single(await s.definition("uses_import.aeth", *position_of(SOURCE, "cosine_hemisphere")))
        path = pathlib.Path(unquote(urlparse(target.uri).path))
        assert path.parts[-3:] == ("stdlib", "sampling", "hemisphere.aeth"), path
        declared = path.read_text().splitlines()[target.range.start.line]
        assert declared[target.range.start.character:].startswith("cosine_hemisphere"), declared

        module = single(await s.definition("uses_import.aeth", *position_of(SOURCE, "hemisphere;")))
        assert module.uri == target.uri and module.range.start.line == 0, module

        local = single(await s.definition("uses_import.aeth", *position_of(SOURCE, "wi;")))
        assert local.uri == s.uri("uses_import.aeth")
        assert (local.range.start.line, local.range.start.character) == position_of(SOURCE, "wi =")

        # A built-in has no definition to go to.
        assert await s.definition("uses_import.aeth", *position_of(SOURCE, "vec3")) in (None, [])


run(test)
