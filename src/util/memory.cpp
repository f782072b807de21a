#include "util/memory.h"

#include <sys/mman.h>

#include <cstdint>

namespace phong {

void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHugePage = 2u << 20;
  if (data == nullptr || bytes < 2 * kHugePage) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (last > first) {
    // The result is ignored on purpose: advice the kernel may not take (no THP) changes nothing.
    (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
}

}  // namespace phong
