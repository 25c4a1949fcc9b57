// Numeric evaluation in double precision, the reference semantics of every node kind (C's
// <cmath> functions; pow of a negative base to a non-integer power is NaN). Select evaluates
// only the side its condition picks, so a guarded density is exactly 0 outside its support.
#pragma once

#include "symbolic/expr.h"

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace aether::symbolic {

// A scalar, vector or matrix value; matrices are stored column by column, booleans as 0 or 1.
struct Value {
    Shape shape;
    std::array<double, 16> data{};

    static Value Scalar(double x);
    static Value Vector(std::vector<double> components);
    double operator[](int i) const { return data[static_cast<std::size_t>(i)]; }
    double& operator[](int i) { return data[static_cast<std::size_t>(i)]; }
};

struct Bindings {
    std::vector<double> uniforms;                      // u0, u1, ...
    std::unordered_map<std::string, Value> parameters; // by name
};

Value Evaluate(Expr e, const Bindings& bindings);
// Evaluate for scalar expressions.
double EvaluateScalar(Expr e, const Bindings& bindings);
// A scalar expression evaluated in single precision: the bindings rounded to float once, then
// every operation in float (C's float overloads), as single-precision generated code computes
// it. The accuracy checks compare it with a high-precision reference.
float EvaluateScalarFloat(Expr e, const Bindings& bindings);

} // namespace aether::symbolic
