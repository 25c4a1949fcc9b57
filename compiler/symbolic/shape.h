// The static shape of an expression: a real or boolean scalar, a real column vector of 2 to 4
// components, or a square real matrix of 2 to 4 columns.
#pragma once

#include <cstdint>
#include <string>

namespace aether::symbolic {

enum class Element : std::uint8_t { Real, Bool };

struct Shape {
    Element element = Element::Real;
    std::uint8_t rows = 1;
    std::uint8_t cols = 1;

    static constexpr Shape Scalar() { return {}; }
    static constexpr Shape Bool() { return {Element::Bool, 1, 1}; }
    static constexpr Shape Vector(int n) {
        return {Element::Real, static_cast<std::uint8_t>(n), 1};
    }
    static constexpr Shape Matrix(int n) {
        return {Element::Real, static_cast<std::uint8_t>(n), static_cast<std::uint8_t>(n)};
    }

    bool IsScalar() const { return element == Element::Real && rows == 1 && cols == 1; }
    bool IsBool() const { return element == Element::Bool; }
    bool IsVector() const { return element == Element::Real && rows > 1 && cols == 1; }
    bool IsMatrix() const { return element == Element::Real && cols > 1; }
    int Size() const { return rows * cols; }
    std::string ToString() const; // "float", "bool", "vec3", "mat3"

    friend bool operator==(const Shape&, const Shape&) = default;
};

inline std::string Shape::ToString() const {
    if (IsBool()) {
        return "bool";
    }
    if (IsScalar()) {
        return "float";
    }
    return (IsVector() ? "vec" : "mat") + std::to_string(rows);
}

} // namespace aether::symbolic
