#include "gl/static_buffer.h"

#include <cstring>
#include <string>
#include <utility>

namespace phong {
namespace {

// Below this a copy costs next to nothing, and a pinned store is whole pages.
[[maybe_unused]] constexpr std::size_t kPinFromBytes = std::size_t(1) << 20;

bool cpuRenderer() {
  // Mesa's software rasterizers name themselves first in GL_RENDERER ("llvmpipe (LLVM 15...)").
  const std::string renderer = glRendererName();
  return renderer.rfind("llvmpipe", 0) == 0 || renderer.rfind("softpipe", 0) == 0;
}

}  // namespace

bool pinsUploads(std::size_t bytes) {
#ifdef __EMSCRIPTEN__
  (void)bytes;
  (void)cpuRenderer;
  return false;  // WebGL copies every upload
#else
  return bytes >= kPinFromBytes && GLAD_GL_AMD_pinned_memory && cpuRenderer();
#endif
}

StaticBuffer::StaticBuffer(GLenum target, const void* data, std::size_t bytes, BufferUpload upload)
    : StaticBuffer(target, data, bytes, upload, nullptr) {}

StaticBuffer::StaticBuffer(GLenum target, const void* data, std::size_t bytes, BufferUpload upload,
                           std::shared_ptr<const void> owner)
    : buffer_(genBuffer()) {
  if (upload == BufferUpload::Auto && pinsUploads(bytes)) {
    if (owner) {
      if (pin(data, bytes)) owner_ = std::move(owner);
    } else if (HostPages pages(bytes); pages) {
      std::memcpy(pages.data(), data, bytes);
      if (pin(pages.data(), bytes)) pages_ = std::move(pages);
    }
  }
  glBindBuffer(target, buffer_.get());
  if (pinned_bytes_ == 0) glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
}

bool StaticBuffer::pin(const void* data, std::size_t bytes) {
  // GL_AMD_pinned_memory: a buffer given its data through this target keeps `data` as its store.
  glBindBuffer(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, buffer_.get());
  glBufferData(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  GLint64 made = 0;
  glGetBufferParameteri64v(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, GL_BUFFER_SIZE, &made);
  glBindBuffer(GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD, 0);
  if (std::size_t(made) != bytes) {
    // The driver refused (its error is taken here): the buffer has no store yet, and is given a
    // copy by the caller.
    (void)glGetError();
    return false;
  }
  pinned_bytes_ = bytes;
  return true;
}

StaticBuffer& StaticBuffer::operator=(StaticBuffer&& other) noexcept {
  if (this != &other) {
    reset();
    pages_ = std::move(other.pages_);
    owner_ = std::move(other.owner_);
    pinned_bytes_ = std::exchange(other.pinned_bytes_, 0);
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

void StaticBuffer::reset() {
  buffer_.reset();
  // The GL may still read the store for a draw it has queued: it finishes before that goes.
  if (pinned_bytes_ > 0) glFinish();
  pages_ = HostPages();
  owner_.reset();
  pinned_bytes_ = 0;
}

}  // namespace phong
