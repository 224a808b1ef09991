#pragma once
// A value or the reason why there is none. Pose code never returns a matrix or a pose from a
// degenerate configuration: it returns a Failure that says why (C++20 has no std::expected).
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace vg::pose6 {

struct Failure {
  std::string reason;
};

template <class T>
class Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}            // NOLINT(google-explicit-constructor)
  Expected(Failure failure) : state_(std::move(failure)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const noexcept { return std::holds_alternative<T>(state_); }
  explicit operator bool() const noexcept { return ok(); }

  // Throws std::logic_error when there is no value: asking for it is a programming error.
  [[nodiscard]] const T& value() const& {
    if (!ok()) throw std::logic_error("Expected::value() on a failure: " + error());
    return std::get<T>(state_);
  }
  [[nodiscard]] T&& value() && {
    if (!ok()) throw std::logic_error("Expected::value() on a failure: " + error());
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  // The reason of a failure; empty when there is a value.
  [[nodiscard]] const std::string& error() const noexcept {
    static const std::string kNone;
    return ok() ? kNone : std::get<Failure>(state_).reason;
  }

 private:
  std::variant<T, Failure> state_;
};

}  // namespace vg::pose6
