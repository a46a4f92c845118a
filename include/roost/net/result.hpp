#pragma once
// Outcomes of network operations as values: a status plus a human-readable reason that the caller logs.
// The net module never logs and never throws for I/O problems.

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace roost::net {

enum class Status {
  kOk,       // the operation did what was asked
  kTimeout,  // nothing went wrong, but the time ran out first
  kClosed,   // the peer closed the connection (or it was closed here before)
  kError,    // anything else: refused, reset, protocol violation, bad address ...
};

constexpr std::string_view statusName(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kTimeout:
      return "timeout";
    case Status::kClosed:
      return "closed";
    case Status::kError:
      return "error";
  }
  return "?";
}

// A value of T, or the status and reason why there is none.
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose, `return value;`
  static Result failure(Status status, std::string reason) { return Result(status, std::move(reason)); }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  Status status() const { return value_ ? Status::kOk : status_; }
  const std::string& error() const { return reason_; }

  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T& operator*() & { return *value_; }
  const T& operator*() const& { return *value_; }
  T&& operator*() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }

 private:
  Result(Status status, std::string reason) : status_(status), reason_(std::move(reason)) {}

  std::optional<T> value_;
  Status status_ = Status::kOk;
  std::string reason_;
};

// The outcome of an operation without a value (a send, a close).
struct Outcome {
  Status status = Status::kOk;
  std::string reason;

  bool ok() const { return status == Status::kOk; }
  explicit operator bool() const { return ok(); }
};

}  // namespace roost::net
