/* -*- c++ -*- ----------------------------------------------------------
   lammps-mca: D3Q19 lattice Boltzmann
   Memory of the lattice: cache-line-aligned arrays (huge pages for large ones) and streaming
   (non-temporal) stores of whole cache lines.
------------------------------------------------------------------------- */

#ifndef LMP_LBE_MEMORY_H
#define LMP_LBE_MEMORY_H

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace LAMMPS_NS {
namespace D3Q19 {

/* ----------------------------------------------------------------------
   Streaming stores.  An ordinary store to a line not in cache first reads it
   (write-allocate).  The populations are written back into the lines the step has just read
   (in place, no such read); the fields a row produces (density, u*) go to arrays not read by
   the step: the kernel computes them in a buffer that stays in cache and stream_copy() writes
   them with non-temporal stores (SSE2: every x86-64), which skip that read.  They pay off
   only for whole cache lines (the arrays are line-aligned, LineVector); a row's partial last
   line is written the ordinary way.  Elsewhere, or for a destination off a line, it is a plain
   copy.  store_fence() orders the streamed data before anything another process could read.
------------------------------------------------------------------------- */

constexpr int LINE = 8;    // doubles per 64-byte cache line
#if defined(__SSE2__)
constexpr bool STREAMING_STORES = true;
#else
constexpr bool STREAMING_STORES = false;
#endif

template <typename T> struct LineAllocator {
  using value_type = T;
  LineAllocator() = default;
  template <typename U> LineAllocator(const LineAllocator<U> &) {}
  // large arrays on 2 MB boundaries, offered to the kernel as transparent huge pages: a fluid
  // step walks 19 + 4 streams, a page each per few rows with 4 kB pages
  static constexpr std::size_t HUGE_PAGE = std::size_t(2) << 20;
  static std::size_t alignment(std::size_t n)
  {
    return n * sizeof(T) >= 2 * HUGE_PAGE ? HUGE_PAGE : LINE * sizeof(double);
  }
  T *allocate(std::size_t n)
  {
    void *p = ::operator new(n * sizeof(T), std::align_val_t(alignment(n)));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (alignment(n) == HUGE_PAGE) madvise(p, n * sizeof(T), MADV_HUGEPAGE);
#endif
    return static_cast<T *>(p);
  }
  void deallocate(T *p, std::size_t n)
  {
    ::operator delete(p, std::align_val_t(alignment(n)));
  }
  template <typename U> bool operator==(const LineAllocator<U> &) const
  {
    return true;
  }
  template <typename U> bool operator!=(const LineAllocator<U> &) const
  {
    return false;
  }
};
using LineVector = std::vector<double, LineAllocator<double>>;

inline void stream_copy(double *dst, const double *src, int n)
{
  int i = 0;
#if defined(__SSE2__)
  // whole lines only: a partly written line leaves the write-combining buffer as a slow
  // partial write, so the tail of a row takes ordinary stores
  if (reinterpret_cast<std::uintptr_t>(dst) % (LINE * sizeof(double)) == 0)
    for (const int whole = n - n % LINE; i < whole; i += 2)
      _mm_stream_pd(dst + i, _mm_loadu_pd(src + i));
#endif
  for (; i < n; i++) dst[i] = src[i];
}

inline void store_fence()
{
#if defined(__SSE2__)
  _mm_sfence();
#endif
}
}    // namespace D3Q19
}    // namespace LAMMPS_NS

#endif
