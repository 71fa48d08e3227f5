// The arrays vertices travel in between the stages (VertexBatch, VertexOutputs): std::vector with
// an allocator that
//  - leaves elements uninitialised when it grows them without a value: the vertex stage writes every
//    output before any stage reads it, and zero-filling the arrays first cost more than the vertex
//    stage itself on a first frame;
//  - asks the kernel for transparent huge pages for arrays of 1 MiB or more (madvise; rounded up to
//    whole 2 MiB pages), so that a first frame of a heavy draw takes a few thousand page faults
//    instead of tens of thousands.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#include <sys/mman.h>

namespace glff {

template <class T>
struct StageAllocator {
  using value_type = T;
  static constexpr size_t kHuge = size_t(2) << 20;  // the x86-64 huge page
  StageAllocator() = default;
  template <class U>
  StageAllocator(const StageAllocator<U>&) {}
  T* allocate(size_t n) {
    const size_t bytes = n * sizeof(T);
    if (bytes < kHuge / 2) return static_cast<T*>(::operator new(bytes));
    void* p = std::aligned_alloc(kHuge, (bytes + kHuge - 1) / kHuge * kHuge);
    if (!p) throw std::bad_alloc();
    madvise(p, (bytes + kHuge - 1) / kHuge * kHuge, MADV_HUGEPAGE);  // advice only: without THP it is plain memory
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kHuge / 2) ::operator delete(p);
    else std::free(p);
  }
  template <class U>
  void construct(U* p) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const StageAllocator<U>&) const { return true; }
};

template <class T>
using StageArray = std::vector<T, StageAllocator<T>>;

}  // namespace glff
