// Large buffers filled once and then read (a model file's bytes, its vertices): the kernel is
// asked for 2 MiB pages before the first write. With Debian's default transparent huge pages
// ("madvise"), a fresh 100 MB buffer otherwise costs 25,000 page faults; on a million-triangle
// model they were a third of the load (bench/big_model_bench.sh).
#pragma once

#include <cstddef>
#include <vector>

namespace phong {

// Advice only: the whole 2 MiB pages inside [data, data + bytes) are marked; nothing happens
// for a small buffer, or where the kernel does not take the advice.
void adviseHugePages(void* data, std::size_t bytes);

// Whole pages of anonymous memory, page-aligned and advised as above: a store a driver can take
// as a GL buffer's own (GL_AMD_pinned_memory, gl/static_buffer.h). Move-only; empty when the
// kernel refused the mapping.
class HostPages {
 public:
  HostPages() = default;
  explicit HostPages(std::size_t bytes);
  ~HostPages();
  HostPages(const HostPages&) = delete;
  HostPages& operator=(const HostPages&) = delete;
  HostPages(HostPages&& other) noexcept;
  HostPages& operator=(HostPages&& other) noexcept;
  void* data() const { return data_; }
  std::size_t size() const { return size_; }  // the bytes asked for
  explicit operator bool() const { return data_ != nullptr; }

 private:
  void release();
  void* data_ = nullptr;
  std::size_t size_ = 0, mapped_ = 0;
};

// reserve(count), with the new buffer advised before anything is written to it.
template <class T>
void reserveLarge(std::vector<T>& values, std::size_t count) {
  values.reserve(count);
  adviseHugePages(values.data(), values.capacity() * sizeof(T));
}

}  // namespace phong
