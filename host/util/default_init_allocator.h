// An allocator whose value-less construct() default-initialises: resize() of
// a vector of trivial structs then leaves the new elements unwritten, so the
// threads that fill them are the first to touch (and fault in) their pages,
// rather than one thread zeroing hundreds of megabytes first.
#pragma once

#include <memory>
#include <new>
#include <type_traits>

namespace smoothrt {

template <class T>
class DefaultInitAllocator : public std::allocator<T> {
 public:
  using std::allocator<T>::allocator;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };

  // Only the value-less form: with arguments, std::allocator_traits falls
  // back to std::construct_at, as for std::allocator.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
};

}  // namespace smoothrt
