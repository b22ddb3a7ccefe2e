// The library's one way to fail where there is no source position to point
// at (a file that cannot be read or written, an unknown option or pass, a
// target that cannot express a program): a value or a message, as LLVM's
// Expected<T> and Error are. Problems at a place in a source go to a
// DiagnosticEngine instead (Diagnostic.h); the public API (brdfc) turns
// both into Diagnostics. [[nodiscard]], so no caller drops a failure.
#pragma once
#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace brdf {

// Why a call failed: one sentence, printed by the tools after "error: ".
struct Failure {
  std::string message;
};
inline Failure failure(std::string message) { return {std::move(message)}; }

template <class T> class [[nodiscard]] Expected {
public:
  Expected(T value) : value_(std::move(value)) {}
  Expected(Failure f) : error_(std::move(f.message)) { assert(!error_.empty() && "a failure says why"); }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  // The message; "" when there is a value.
  const std::string &error() const { return error_; }

  T &operator*() & { return checked(); }
  const T &operator*() const & { return const_cast<Expected *>(this)->checked(); }
  T operator*() && { return std::move(checked()); }
  T *operator->() { return &checked(); }
  const T *operator->() const { return &const_cast<Expected *>(this)->checked(); }

private:
  T &checked() {
    assert(value_ && "the value of a failed call");
    return *value_;
  }
  std::optional<T> value_;
  std::string error_;
};

// Success, or a failure with its message.
template <> class [[nodiscard]] Expected<void> {
public:
  Expected() = default;
  Expected(Failure f) : error_(std::move(f.message)) { assert(!error_.empty() && "a failure says why"); }

  bool ok() const { return error_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::string &error() const { return error_; }

private:
  std::string error_;
};

using Status = Expected<void>;

// A failure passed on: `return forward(status);` from a function that
// returns another Expected.
template <class T> Failure forward(const Expected<T> &failed) {
  assert(!failed.ok());
  return {failed.error()};
}

} // namespace brdf
