#include "frontend/source_manager.h"

#include <catch2/catch.hpp>

using namespace aether::frontend;

TEST_CASE("offsets map to 1-based lines and byte columns", "[frontend][source]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("a.aeth", "ab\ncd\r\n\nxyz");
    CHECK(f.Position(0).line == 1);
    CHECK(f.Position(1).column == 2);
    CHECK(f.Position(3).line == 2);
    CHECK(f.Position(3).column == 1);
    CHECK(f.Position(8).line == 4);
    CHECK(f.Position(10).column == 3);
    CHECK(f.Position(11).column == 4); // one past the end: where end of file is reported
}

TEST_CASE("source lines come without their terminators", "[frontend][source]") {
    SourceManager sm;
    const SourceFile& f = sm.AddFile("a.aeth", "ab\ncd\r\n\nxyz");
    CHECK(f.Line(1) == "ab");
    CHECK(f.Line(2) == "cd");
    CHECK(f.Line(3).empty());
    CHECK(f.Line(4) == "xyz");
    CHECK(f.Line(5).empty());
}
