// Result<T>: the error-as-value type used on every path that can fail.
//
// uno never lets an exception cross the real-time path; functions that can
// fail return Result<T> (a value or an Error). It is a deliberately small
// subset of C++23 std::expected so that it can be swapped for it later.
#pragma once

#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace uno {

// The CLI maps these one-to-one onto its exit codes (README.md, "The CLI").
enum class ErrorCode : int {
  kUsage = 2,    // bad arguments or configuration (message says what and where)
  kInput = 3,    // missing or corrupt input file (message names file and line/frame)
  kRuntime = 4,  // failure while running (device lost, capacity exceeded, ...)
};

struct Error {
  ErrorCode code = ErrorCode::kRuntime;
  std::string message;
};

inline Error usage_error(std::string message) { return {ErrorCode::kUsage, std::move(message)}; }
inline Error input_error(std::string message) { return {ErrorCode::kInput, std::move(message)}; }
inline Error runtime_error(std::string message) { return {ErrorCode::kRuntime, std::move(message)}; }

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return check(), std::get<0>(state_); }
  const T& value() const& { return check(), std::get<0>(state_); }
  T&& value() && { return check(), std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { return std::get<1>(state_); }

 private:
  // Reading the value of a failed Result is a programming error, not a
  // recoverable condition: abort loudly instead of returning garbage.
  void check() const {
    if (!ok()) std::abort();
  }
  std::variant<T, Error> state_;
};

// Result<void>: success carries nothing.
struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Ok{}; }

}  // namespace uno

// Propagates an error from an expression returning Result<...>.
#define UNO_TRY(expr)                                  \
  do {                                                 \
    auto uno_try_result_ = (expr);                     \
    if (!uno_try_result_.ok()) return uno_try_result_.error(); \
  } while (0)
