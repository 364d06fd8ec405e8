#ifndef DUALQUAT_EXPECTED_HPP
#define DUALQUAT_EXPECTED_HPP

/// @file
/// @brief `Expected<V>`: a value, or the message that says why there is none. What the library's
/// validating constructors return for data from outside (files, editors, the network).
///
/// The error policy of dualquat:
/// - a precondition the caller controls (unit inputs, pointers, lengths) is checked by
///   DUALQUAT_ASSERT in debug builds; with checks off the result is defined (NaN for invalid
///   numbers), never undefined behaviour;
/// - data that may be invalid goes through a `try_` function: `std::optional` where there is one
///   way to fail (try_normalize), `Expected` where there are several, with a message that names
///   what is wrong (which element, which value) and what to do.
///
/// The members follow C++23's std::expected, so code can move to it later.

#include <optional>
#include <string>
#include <utility>

#include <dualquat/config.hpp>

namespace dualquat {

/// @brief A value of type V, or the message that says why there is none (see the file
/// comment for the error policy).
template <class V>
class Expected {
public:
    /// A value.
    [[nodiscard]] static Expected success(V value) {
        Expected e;
        e.value_.emplace(std::move(value));
        return e;
    }
    /// No value, and why.
    [[nodiscard]] static Expected failure(const std::string& message) {
        Expected e;
        e.error_ = message;
        return e;
    }

    /// Whether there is a value.
    [[nodiscard]] bool has_value() const noexcept { return value_.has_value(); }
    /// has_value().
    explicit operator bool() const noexcept { return has_value(); }

    /// The value. @pre has_value(); without one it throws std::bad_optional_access (checks off
    /// too: never undefined behaviour).
    [[nodiscard]] V& value() & {
        DUALQUAT_ASSERT(has_value(), "Expected::value(): no value; read error() for why");
        return value_.value();
    }
    /// The value (const). @pre has_value().
    [[nodiscard]] const V& value() const& {
        DUALQUAT_ASSERT(has_value(), "Expected::value(): no value; read error() for why");
        return value_.value();
    }
    /// The value, moved out. @pre has_value().
    [[nodiscard]] V&& value() && {
        DUALQUAT_ASSERT(has_value(), "Expected::value(): no value; read error() for why");
        return std::move(value_).value();
    }
    /// value().
    [[nodiscard]] V& operator*() & { return value(); }
    /// value().
    [[nodiscard]] const V& operator*() const& { return value(); }
    /// &value().
    [[nodiscard]] V* operator->() { return &value(); }
    /// &value().
    [[nodiscard]] const V* operator->() const { return &value(); }

    /// Why there is no value; empty when there is one.
    [[nodiscard]] const std::string& error() const noexcept { return error_; }

private:
    Expected() = default;
    std::optional<V> value_;
    std::string error_;
};

}  // namespace dualquat

#endif  // DUALQUAT_EXPECTED_HPP
