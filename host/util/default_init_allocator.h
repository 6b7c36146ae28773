// An allocator whose value-less construct() default-initialises: resize() of
// a vector of trivial structs then leaves the new elements unwritten, so the
// threads that fill them are the first to touch (and fault in) their pages,
// rather than one thread zeroing hundreds of megabytes first.
#pragma once

#include <memory>
#include <new>
#include <type_traits>
#include <utility>

namespace smoothrt {

template <class T>
class DefaultInitAllocator : public std::allocator<T> {
 public:
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace smoothrt
