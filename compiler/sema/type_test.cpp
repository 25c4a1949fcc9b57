#include "sema/type.h"

#include <catch2/catch.hpp>

using namespace aether::sema;

TEST_CASE("types are interned: equal types are one object", "[sema][types]") {
    TypeTable t;
    CHECK(t.Vector(3) == t.Vector(3));
    CHECK(t.Vector(3) != t.Vector(2));
    CHECK(t.Array(t.Float(), 4) == t.Array(t.Float(), 4));
    CHECK(t.Array(t.Float(), 4) != t.Array(t.Float(), std::nullopt));
    CHECK(t.Tuple({t.Int(), t.Bool()}) == t.Tuple({t.Int(), t.Bool()}));
    CHECK(t.Callable(CallableKind::Strategy, {t.Runtime(RuntimeKind::Path)}, t.Vector(3))
          != t.Callable(CallableKind::Function, {t.Runtime(RuntimeKind::Path)}, t.Vector(3)));
}

TEST_CASE("types print as they are written", "[sema][types]") {
    TypeTable t;
    CHECK(ToString(t.Array(t.Vector(2), 8)) == "[vec2; 8]");
    CHECK(ToString(t.Tuple({t.Runtime(RuntimeKind::Vertex), t.Runtime(RuntimeKind::Vertex)}))
          == "(Vertex, Vertex)");
    CHECK(ToString(t.Callable(CallableKind::Strategy, {t.Runtime(RuntimeKind::Path)}, t.Rgb()))
          == "strategy(Path) -> rgb");
}

TEST_CASE("assignability: identity, int to float, sized to unsized arrays, opaque types",
          "[sema][types]") {
    TypeTable t;
    CHECK(IsAssignable(t.Int(), t.Float()));
    CHECK_FALSE(IsAssignable(t.Float(), t.Int()));
    CHECK(IsAssignable(t.Array(t.Int(), 3), t.Array(t.Float(), std::nullopt)));
    CHECK_FALSE(IsAssignable(t.Array(t.Float(), std::nullopt), t.Array(t.Float(), 3)));
    CHECK(IsAssignable(t.Tuple({t.Int(), t.Unknown()}), t.Tuple({t.Float(), t.Vector(3)})));
    CHECK_FALSE(IsAssignable(t.Vector(2), t.Vector(3)));
    CHECK(IsAssignable(t.Error(), t.Vector(3)));
    CHECK(IsAssignable(t.Vector(3), t.Unknown()));
}
