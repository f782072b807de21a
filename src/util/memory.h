// Large buffers filled once and then read (a model file's bytes, its vertices): the kernel is
// asked for 2 MiB pages before the first write. With Debian's default transparent huge pages
// ("madvise"), a fresh 100 MB buffer otherwise costs 25,000 page faults; on a million-triangle
// model they were a third of the load (bench/big_model_bench.sh).
#pragma once

#include <cstddef>
#include <future>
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

// Has the kernel map the pages of [data, data + bytes) (MADV_POPULATE_WRITE, Linux 5.14) on a
// second thread, from construction until destruction, which waits for it: a buffer about to be
// filled gets its fresh pages zeroed on two cores, not one. It writes nothing into the memory,
// which the caller may fill meanwhile; advice only (nothing happens below 16 MiB, or where the
// kernel lacks it).
class PopulateInBackground {
 public:
  PopulateInBackground(void* data, std::size_t bytes);
  ~PopulateInBackground();
  PopulateInBackground(const PopulateInBackground&) = delete;
  PopulateInBackground& operator=(const PopulateInBackground&) = delete;

 private:
  std::future<void> done_;
};

// reserve(count), with the new buffer advised before anything is written to it.
template <class T>
void reserveLarge(std::vector<T>& values, std::size_t count) {
  values.reserve(count);
  adviseHugePages(values.data(), values.capacity() * sizeof(T));
}

}  // namespace phong
