#pragma once
// An optional value kept on the heap: the size of a pointer where a
// std::optional<T> holds all of T. For a member that most of many objects
// leave empty: the grasp of an affordance. One face pair in 40 is valid on
// the benchmark's 800 faces, a Grasp takes 272 bytes, and as a
// std::optional the grasps made the 320k affordances 140 MB instead of
// 54 MB, with the time to clear and write them.

#include <memory>
#include <optional>
#include <utility>

namespace tg {

// The part of std::optional's interface the code uses, with value
// semantics: a copy copies the value.
template <typename T>
class Boxed {
 public:
  Boxed() = default;
  Boxed(std::nullopt_t) {}                                            // NOLINT: converts, as std::optional does
  Boxed(T value) : value_(std::make_unique<T>(std::move(value))) {}  // NOLINT: converts, as std::optional does
  Boxed(const Boxed& other) : value_(other ? std::make_unique<T>(*other) : nullptr) {}
  Boxed(Boxed&&) noexcept = default;
  Boxed& operator=(const Boxed& other) {
    if (this != &other) value_ = other ? std::make_unique<T>(*other) : nullptr;
    return *this;
  }
  Boxed& operator=(Boxed&&) noexcept = default;
  ~Boxed() = default;

  bool has_value() const { return value_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  T& operator*() { return *value_; }
  const T& operator*() const { return *value_; }
  T* operator->() { return value_.get(); }
  const T* operator->() const { return value_.get(); }
  void reset() { value_.reset(); }

 private:
  std::unique_ptr<T> value_;
};

}  // namespace tg
