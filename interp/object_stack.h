// The operand and execution stacks: a vector of objects whose push and pop are inline pointer
// bumps, with growth out of line. Pushing is most of what an operator does; with std::vector the
// push stayed an out-of-line call, so every pushed object was first built in memory and then
// copied, the copy waiting on the narrower stores that had just built it.
#pragma once

#include <cstddef>
#include <iterator>
#include <memory>

#include "interp/object.h"

namespace sinew::interp {

class ObjectStack {
 public:
  using iterator = Object*;
  using const_iterator = const Object*;

  ObjectStack() = default;
  ObjectStack(const ObjectStack&) = delete;
  ObjectStack& operator=(const ObjectStack&) = delete;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Object& operator[](size_t i) { return data_[i]; }
  const Object& operator[](size_t i) const { return data_[i]; }
  Object& back() { return data_[size_ - 1]; }
  const Object& back() const { return data_[size_ - 1]; }
  Object* data() { return data_.get(); }

  Object* begin() { return data_.get(); }
  Object* end() { return data_.get() + size_; }
  const Object* begin() const { return data_.get(); }
  const Object* end() const { return data_.get() + size_; }
  std::reverse_iterator<Object*> rbegin() { return std::reverse_iterator<Object*>(end()); }
  std::reverse_iterator<Object*> rend() { return std::reverse_iterator<Object*>(begin()); }
  std::reverse_iterator<const Object*> rbegin() const {
    return std::reverse_iterator<const Object*>(end());
  }
  std::reverse_iterator<const Object*> rend() const {
    return std::reverse_iterator<const Object*>(begin());
  }

  // `o` may be an element of this stack (dup pushes its own top): growth copies it first.
  void push_back(const Object& o) {
    if (size_ == capacity_) {
      pushGrowing(o);
      return;
    }
    data_[size_++] = o;
  }
  void pop_back() { --size_; }
  void drop(size_t n) { size_ -= n; }  // n <= size()
  void clear() { size_ = 0; }
  // Shrinks to n, or grows to n with null objects.
  void resize(size_t n) {
    if (n > capacity_) grow(n);
    for (size_t i = size_; i < n; ++i) data_[i] = Object();
    size_ = n;
  }
  // Appends [first, last), which must not lie in this stack.
  void append(const Object* first, const Object* last) {
    size_t n = static_cast<size_t>(last - first);
    if (size_ + n > capacity_) grow(size_ + n);
    std::copy(first, last, data_.get() + size_);
    size_ += n;
  }

 private:
  // Takes its object by value, so the copy is made before the old buffer is freed.
  void pushGrowing(Object o) {
    grow(size_ + 1);
    data_[size_++] = o;
  }
  void grow(size_t needed) {
    size_t capacity = capacity_ ? capacity_ : 64;
    while (capacity < needed) capacity *= 2;
    auto data = std::make_unique<Object[]>(capacity);
    std::copy(begin(), end(), data.get());
    data_ = std::move(data);
    capacity_ = capacity;
  }

  std::unique_ptr<Object[]> data_;
  size_t size_ = 0, capacity_ = 0;
};

}  // namespace sinew::interp
