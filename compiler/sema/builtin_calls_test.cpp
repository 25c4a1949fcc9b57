#include "sema/builtin_calls.h"

#include <catch2/catch.hpp>

using namespace aether::sema;

TEST_CASE("math built-ins apply componentwise and keep ints where they should",
          "[sema][builtins]") {
    TypeTable t;
    CHECK(TypeBuiltinCall("sqrt", {}, {t.Int()}, t).result == t.Float());
    CHECK(TypeBuiltinCall("sqrt", {}, {t.Vector(3)}, t).result == t.Vector(3));
    CHECK(TypeBuiltinCall("abs", {}, {t.Int()}, t).result == t.Int());
    CHECK(TypeBuiltinCall("min", {}, {t.Int(), t.Int()}, t).result == t.Int());
    CHECK(TypeBuiltinCall("min", {}, {t.Int(), t.Float()}, t).result == t.Float());
    CHECK(TypeBuiltinCall("max", {}, {t.Rgb(), t.Float()}, t).result == t.Rgb());
    CHECK(TypeBuiltinCall("sqrt", {}, {t.Bool()}, t).result == nullptr);
    CHECK(TypeBuiltinCall("atan2", {}, {t.Vector(2), t.Vector(2)}, t).result == nullptr);
}

TEST_CASE("constructors count components", "[sema][builtins]") {
    TypeTable t;
    CHECK(TypeBuiltinCall("vec3", {}, {t.Float(), t.Int(), t.Float()}, t).result == t.Vector(3));
    CHECK(TypeBuiltinCall("vec3", {}, {t.Vector(2), t.Float()}, t).result == t.Vector(3));
    CHECK(TypeBuiltinCall("vec3", {}, {t.Float()}, t).result == t.Vector(3));
    const CallTyping wrong = TypeBuiltinCall("vec3", {}, {t.Vector(2), t.Vector(2)}, t);
    CHECK(wrong.result == nullptr);
    CHECK(wrong.problem == "'vec3' needs 3 components (or one number for all), but 4 were given");
    CHECK(TypeBuiltinCall("rgb", {}, {t.Float(), t.Float()}, t).result == nullptr);
}

TEST_CASE("sampling and MIS built-ins", "[sema][builtins]") {
    TypeTable t;
    const Type* path = t.Runtime(RuntimeKind::Path);
    CHECK(TypeBuiltinCall("uniform2", {}, {}, t).result == t.Vector(2));
    CHECK(TypeBuiltinCall("choose", {}, {t.Array(t.Vector(3), 2), t.Array(t.Float(), 2)}, t).result
          == t.Vector(3));
    CHECK(TypeBuiltinCall("choose", {}, {t.Array(t.Int(), 2), t.Array(t.Float(), 3)}, t).result
          == nullptr);
    CHECK(TypeBuiltinCall("combine", {"power"}, {path, path, path}, t).result
          == t.Array(t.Runtime(RuntimeKind::Candidate), std::nullopt));
    CHECK(TypeBuiltinCall("combine", {}, {path}, t).result == nullptr);
    CHECK(TypeBuiltinCall("combine", {"power"}, {t.Float()}, t).result == nullptr);
}

TEST_CASE("methods and fields of built-in types", "[sema][builtins]") {
    TypeTable t;
    const Type* path = t.Runtime(RuntimeKind::Path);
    CHECK(TypeMethodCall(path, "slice", {t.Int(), t.Int()}, t).result == path);
    CHECK(TypeMethodCall(path, "pdf", {}, t).result == t.Float());
    CHECK(TypeMethodCall(path, "slice", {t.Float(), t.Int()}, t).result == nullptr);
    CHECK(TypeMethodCall(path, "length", {}, t).problem.empty()); // no such method
    CHECK(TypeField(t.Vector(2), "y", t) == t.Float());
    CHECK(TypeField(t.Vector(2), "z", t) == nullptr);
    CHECK(TypeField(t.Runtime(RuntimeKind::Candidate), "weight", t) == t.Float());
}
