// util/memory.h: whole pages for a driver to read (HostPages), and pages mapped ahead on a second
// thread (PopulateInBackground), on this machine's real kernel.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "util/memory.h"

namespace phong {
namespace {

std::uintptr_t pageSize() { return std::uintptr_t(::sysconf(_SC_PAGESIZE)); }

// How many of the pages of [data, data + bytes) are mapped (mincore).
std::size_t residentPages(const void* data, std::size_t bytes) {
  const std::uintptr_t page = pageSize();
  const auto begin = reinterpret_cast<std::uintptr_t>(data) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes + page - 1) & ~(page - 1);
  std::vector<unsigned char> flags((end - begin) / page);
  if (::mincore(reinterpret_cast<void*>(begin), end - begin, flags.data()) != 0) return 0;
  std::size_t resident = 0;
  for (unsigned char flag : flags) resident += flag & 1;
  return resident;
}

TEST(HostPages, ArePageAlignedZeroedWritableAndMoveOnly) {
  HostPages pages(3 * pageSize() + 5);
  ASSERT_TRUE(pages);
  EXPECT_EQ(pages.size(), 3 * pageSize() + 5);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(pages.data()) % pageSize(), 0u);
  auto* bytes = static_cast<unsigned char*>(pages.data());
  for (std::size_t i = 0; i < pages.size(); ++i) ASSERT_EQ(bytes[i], 0) << i;
  std::memset(bytes, 0xab, pages.size());
  HostPages moved = std::move(pages);
  EXPECT_FALSE(pages);  // NOLINT(bugprone-use-after-move): moved-from is empty, by contract
  EXPECT_EQ(moved.data(), bytes);
  EXPECT_EQ(static_cast<unsigned char*>(moved.data())[moved.size() - 1], 0xab);
  EXPECT_FALSE(HostPages(0));
}

TEST(PopulateInBackground, MapsThePagesAheadAndLeavesWhatIsWrittenMeanwhile) {
  const std::size_t count = (48u << 20) / sizeof(std::uint32_t);  // 48 MiB
  std::vector<std::uint32_t> values;
  values.reserve(count);
  // A kernel before 5.14 has no MADV_POPULATE_WRITE: then the pages fault in as written.
  HostPages probe(pageSize());
#ifdef MADV_POPULATE_WRITE
  const bool kernel_populates = ::madvise(probe.data(), pageSize(), MADV_POPULATE_WRITE) == 0;
#else
  const bool kernel_populates = false;
#endif
  const std::size_t half = count / 2;
  {
    const PopulateInBackground second_half(values.data() + half, (count - half) * 4);
    for (std::size_t i = 0; i < count; ++i) values.push_back(std::uint32_t(i * 2654435761u));
  }
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(values[i], std::uint32_t(i * 2654435761u));

  // Ahead of any write: a fresh mapping's pages are mapped once the populate is done.
  const HostPages fresh(count * 4);
  const std::size_t pages = (count * 4) / pageSize();
  EXPECT_LT(residentPages(fresh.data(), count * 4), pages / 2);
  PopulateInBackground(fresh.data(), count * 4);  // maps ahead, then joins as it goes
  if (kernel_populates) {
    EXPECT_GE(residentPages(fresh.data(), count * 4), pages - 2);
  }

  // Below 16 MiB it does nothing (a thread costs more than the faults).
  const HostPages small(1u << 20);
  PopulateInBackground(small.data(), 1u << 20);
  EXPECT_LT(residentPages(small.data(), 1u << 20), (1u << 20) / pageSize() / 2);
}

}  // namespace
}  // namespace phong
