// A GL buffer filled once and only read after: a model's vertices and indices.
//
// glBufferData copies into memory the driver allocates. On a CPU renderer (Mesa's llvmpipe or
// softpipe) that copy is all an upload is, and a fresh 100 MB of it costs 25,000 page faults:
// 80–115 ms of a million-triangle model's first frame (bench/big_model_bench.sh). Where such a
// renderer offers GL_AMD_pinned_memory, a large buffer is instead made over pages this object
// owns (util/memory.h's HostPages, advised for 2 MiB pages): the driver reads them where they
// are. Where the caller can share the store it already has (a loaded model's vectors, held by a
// shared_ptr), the driver reads that one, and nothing is copied at all. On a GPU the data is
// copied as usual, into the GPU's own memory, where drawing reads it fastest.
#pragma once

#include <cstddef>
#include <memory>
#include <utility>

#include "gl/gl_objects.h"
#include "util/memory.h"

namespace phong {

enum class BufferUpload {
  Auto,  // pinned where that saves the copy (a CPU renderer with the extension, a large buffer)
  Copy,  // always glBufferData (the tests compare the two)
};

// Whether Auto pins a buffer of `bytes` in the current context.
bool pinsUploads(std::size_t bytes);

class StaticBuffer {
 public:
  StaticBuffer() = default;
  // Binds the new buffer to `target` (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER) and fills it
  // with `bytes` from `data`; `data` may go away afterwards.
  StaticBuffer(GLenum target, const void* data, std::size_t bytes, BufferUpload upload);
  // The same where `owner` keeps `data` alive and unchanged: where it pins, the buffer reads
  // `data` itself and holds `owner` for as long as it lives.
  StaticBuffer(GLenum target, const void* data, std::size_t bytes, BufferUpload upload,
               std::shared_ptr<const void> owner);
  ~StaticBuffer() { reset(); }
  StaticBuffer(const StaticBuffer&) = delete;
  StaticBuffer& operator=(const StaticBuffer&) = delete;
  StaticBuffer(StaticBuffer&& other) noexcept { *this = std::move(other); }
  StaticBuffer& operator=(StaticBuffer&& other) noexcept;

  GLuint get() const { return buffer_.get(); }
  explicit operator bool() const { return bool(buffer_); }
  std::size_t pinnedBytes() const { return pinned_bytes_; }  // 0 when copied
  bool sharesStore() const { return bool(owner_); }          // pinned over the caller's data
  // Deletes the buffer; pinned pages are unmapped only once the GL has finished with them.
  void reset();

 private:
  // Filled over `data` (pages_ or the owner's): false when the driver refused.
  bool pin(const void* data, std::size_t bytes);

  HostPages pages_;                    // a pinned copy, or
  std::shared_ptr<const void> owner_;  // the caller's store, pinned as it is
  std::size_t pinned_bytes_ = 0;
  GlBuffer buffer_;
};

}  // namespace phong
