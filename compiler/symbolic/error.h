// The error channel of derivations: an inversion or density derivation that fails says which
// subexpression it could not handle, with the caller's source tag for that node if it set one.
#pragma once

#include "symbolic/context.h"
#include "symbolic/expr.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace aether::symbolic {

struct DerivationError {
    std::string message;
    Expr subexpression;
    std::optional<SourceTag> tag;

    static DerivationError At(Expr e, std::string message) {
        return {std::move(message), e, e ? e->context().SourceTagOf(e) : std::nullopt};
    }
};

template <typename T>
class Result {
public:
    Result(T value) : v_(std::move(value)) {}
    Result(DerivationError error) : v_(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(v_); }
    explicit operator bool() const { return ok(); }
    const T& value() const {
        if (!ok()) {
            throw std::logic_error("Result: " + error().message);
        }
        return std::get<T>(v_);
    }
    const T& operator*() const { return value(); }
    const T* operator->() const { return &value(); }
    const DerivationError& error() const { return std::get<DerivationError>(v_); }

private:
    std::variant<T, DerivationError> v_;
};

} // namespace aether::symbolic
