#pragma once
// A value or an error, for library code that reports failures as values (CONVENTIONS.md,
// "Errors"). std::expected is C++23 and not usable with every compiler the project builds with
// (clang 14 for the fuzzers), so this is the small subset we need.
#include <cassert>
#include <utility>
#include <variant>

namespace ssl::core {

template <class E>
struct Unexpected {
  // A constructor rather than an aggregate: clang 14 has no parenthesised aggregate
  // initialisation, and both Unexpected(e) and Unexpected{e} are written in the project.
  explicit Unexpected(E e) : error(std::move(e)) {}
  E error;
};
template <class E>
Unexpected(E) -> Unexpected<E>;

template <class T, class E>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Expected(Unexpected<E> u) : state_(std::in_place_index<1>, std::move(u.error)) {}  // NOLINT

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  const E& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, E> state_;
};

// For operations that produce nothing but may fail.
struct Ok {};

}  // namespace ssl::core
