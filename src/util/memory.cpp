#include "util/memory.h"

#include <sys/mman.h>

#include <unistd.h>

#include <cstdint>
#include <system_error>
#include <utility>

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

PopulateInBackground::PopulateInBackground(void* data, std::size_t bytes) {
  constexpr std::size_t kFromBytes = std::size_t(16) << 20;
#ifdef MADV_POPULATE_WRITE
  if (data == nullptr || bytes < kFromBytes) return;
  const auto page = std::uintptr_t(::sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  try {
    done_ = std::async(std::launch::async, [begin, end] {
      // The result is ignored on purpose: pages the kernel does not map now fault as usual.
      (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
    });
  } catch (const std::system_error&) {
    // No thread to spare: the pages fault in as they are written.
  }
#else
  (void)data;
  (void)bytes;
  (void)kFromBytes;
#endif
}

PopulateInBackground::~PopulateInBackground() {
  if (done_.valid()) done_.wait();
}

HostPages::HostPages(std::size_t bytes) {
  if (bytes == 0) return;
  const auto page = std::size_t(::sysconf(_SC_PAGESIZE));
  const std::size_t mapped = (bytes + page - 1) / page * page;
  void* data = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (data == MAP_FAILED) return;
  adviseHugePages(data, mapped);
  data_ = data;
  size_ = bytes;
  mapped_ = mapped;
}

HostPages::~HostPages() { release(); }

HostPages::HostPages(HostPages&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, 0)) {}

HostPages& HostPages::operator=(HostPages&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, 0);
  }
  return *this;
}

void HostPages::release() {
  if (data_ != nullptr) ::munmap(data_, mapped_);
  data_ = nullptr;
  size_ = mapped_ = 0;
}

}  // namespace phong
