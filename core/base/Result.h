#pragma once
// A value or the message that says what is wrong: core never throws at its callers, never exits
// and never prints. An error a user may read as a station's or a span's reason carries its kind
// and numbers (detail, core/base/Message.h) beside core's English.

#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "core/base/Message.h"

namespace apsida::core {

struct Error {
    std::string message;  ///< core's English: for logs and the commands that print it as it is
    Message detail{};     ///< the kind and its numbers (None where no user reads it as a reason)
};

template <class T>
class Result {
  public:
    Result(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
    Result(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

    [[nodiscard]] bool ok() const { return std::holds_alternative<T>(data_); }
    explicit operator bool() const { return ok(); }

    [[nodiscard]] const T& value() const& { return std::get<T>(data_); }
    [[nodiscard]] T& value() & { return std::get<T>(data_); }
    [[nodiscard]] T&& value() && { return std::get<T>(std::move(data_)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }

    [[nodiscard]] const std::string& error() const { return std::get<Error>(data_).message; }
    [[nodiscard]] const Error& failure() const { return std::get<Error>(data_); }
    /// The error as a message: its detail, or (no kind) an Unworded message with core's English.
    [[nodiscard]] Message errorMessage() const {
        const Error& e = failure();
        return e.detail.empty() ? unworded(e.message) : e.detail;
    }

  private:
    std::variant<T, Error> data_;
};

}  // namespace apsida::core
