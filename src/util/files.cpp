#include "util/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>

#include "util/error.h"
#include "util/memory.h"

namespace phong {
namespace {

namespace fs = std::filesystem;

std::string typeName(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// strerror's words for the errors a path can give, in the project's lower-case style.
std::string reason(int error) {
  switch (error) {
    case ENOENT:
      return "not found";
    case ELOOP:
      return "too many levels of symbolic links";
    case ENOTDIR:
      return "not found (a part of the path is not a folder)";
    case EACCES:
      return "permission denied";
    case ENAMETOOLONG:
      return "file name too long";
    default:
      return std::strerror(error);
  }
}

[[noreturn]] void failRead(const std::string& path, int error) {
  if (error == ENOENT || error == ELOOP || error == ENOTDIR) throw Error(path, reason(error));
  throw Error(path, "cannot read: " + reason(error));
}

void requireRegular(const std::string& path, const struct stat& info, std::uint64_t max_bytes,
                    const char* what) {
  if (S_ISDIR(info.st_mode)) throw Error(path, "is a folder");
  if (!S_ISREG(info.st_mode)) {
    throw Error(path, "is not a regular file (" + typeName(info.st_mode) + ")");
  }
  if (std::uint64_t(info.st_size) > max_bytes) {
    throw Error(
        path, "is larger than " + std::to_string(max_bytes / kMiB) + " MiB, the limit for " + what);
  }
}

// A file descriptor closed on every path out.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Every file this process has read through the one reader, by device and inode (whatever path
// named it), so that the one writer can refuse to replace any of them: no output flag of any
// command can overwrite an input, whether or not the command thought to check.
class InputsRead {
 public:
  void add(const struct stat& info, const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Input& input : inputs_) {
      if (input.device == info.st_dev && input.inode == info.st_ino) return;
    }
    inputs_.push_back({info.st_dev, info.st_ino, path});
  }
  // The path an input was read as, or "" when `info` is no input.
  std::string find(const struct stat& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Input& input : inputs_) {
      if (input.device == info.st_dev && input.inode == info.st_ino) return input.path;
    }
    return "";
  }
  void forget(const struct stat& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = inputs_.begin(); it != inputs_.end(); ++it) {
      if (it->device == info.st_dev && it->inode == info.st_ino) {
        inputs_.erase(it);
        return;
      }
    }
  }

 private:
  struct Input {
    dev_t device;
    ino_t inode;
    std::string path;
  };
  std::mutex mutex_;
  std::vector<Input> inputs_;
};

InputsRead& inputsRead() {
  static InputsRead inputs;
  return inputs;
}

// Opened without blocking (a FIFO with no writer would block open() itself), then checked on the
// descriptor: what is read is what was checked.
int openChecked(const std::string& path, std::uint64_t max_bytes, const char* what,
                std::uint64_t* size) {
  Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) failRead(path, errno);
  struct stat info;
  if (::fstat(file.fd, &info) != 0) failRead(path, errno);
  requireRegular(path, info, max_bytes, what);
  inputsRead().add(info, path);
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
  *size = std::uint64_t(info.st_size);
  const int fd = file.fd;
  file.fd = -1;
  return fd;
}

void writeAll(int fd, const std::vector<std::uint8_t>& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path, "cannot write: " + reason(n < 0 ? errno : ENOSPC));
    done += std::size_t(n);
  }
}

// Where writing `path` really goes: the file at the end of its symbolic links (which may not
// exist yet), so that a link stays a link and its target gets the new bytes.
fs::path followLinks(const std::string& path) {
  fs::path current(path);
  for (int hops = 0; hops < 40; ++hops) {
    struct stat info;
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
    std::error_code ec;
    const fs::path next = fs::read_symlink(current, ec);
    if (ec) throw Error(path, "cannot write: " + ec.message());
    current = next.is_absolute() ? next : current.parent_path() / next;
  }
  throw Error(path, "cannot write: too many levels of symbolic links");
}

enum class TargetKind { Replace, WriteInto };

TargetKind classifyTarget(const std::string& path, const fs::path& resolved, mode_t* mode) {
  struct stat info;
  *mode = 0;
  if (::stat(resolved.c_str(), &info) != 0) {
    if (errno == ENOENT) return TargetKind::Replace;
    throw Error(path, "cannot write: " + reason(errno));
  }
  if (S_ISREG(info.st_mode)) {
    *mode = info.st_mode & 07777;
    return TargetKind::Replace;
  }
  if (S_ISDIR(info.st_mode)) throw Error(path, "cannot write: is a folder");
  if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return TargetKind::WriteInto;
  throw Error(path, "cannot write: is " + typeName(info.st_mode) +
                        " (phong-demo writes regular files, character devices and FIFOs)");
}

void writeInto(const std::string& path, const fs::path& resolved,
               const std::vector<std::uint8_t>& bytes) {
  // Non-blocking open: a FIFO nobody reads fails with ENXIO rather than hanging.
  Descriptor file{::open(resolved.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    if (errno == ENXIO) throw Error(path, "cannot write: a FIFO with no reader");
    throw Error(path, "cannot write: " + reason(errno));
  }
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags >= 0) ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK);
  writeAll(file.fd, bytes, path);
}

// A new temporary beside `resolved` (rename() stays within one filesystem), "." + name + suffix,
// the name cut so that the whole fits in NAME_MAX whenever the target's own name does.
std::string writeTemporary(const std::string& path, const fs::path& resolved, mode_t mode,
                           const std::vector<std::uint8_t>& bytes) {
  static std::random_device random;
  const std::string name = resolved.filename().string();
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string suffix =
        ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(random() & 0xffffff);
    const std::size_t room = NAME_MAX - 1 - suffix.size();
    const fs::path temporary =
        resolved.parent_path() / ("." + name.substr(0, std::min(name.size(), room)) + suffix);
    // O_EXCL: never through a link or over a file someone planted at the temporary's name.
    Descriptor file{::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666)};
    if (file.fd < 0) {
      if (errno == EEXIST) continue;
      throw Error(path, "cannot write: " + reason(errno));
    }
    try {
      if (mode != 0) ::fchmod(file.fd, mode);  // a replaced file keeps its permissions
      writeAll(file.fd, bytes, path);
      if (::close(file.fd) != 0) {
        file.fd = -1;
        throw Error(path, "cannot write: " + reason(errno));
      }
      file.fd = -1;
    } catch (...) {
      ::unlink(temporary.c_str());
      throw;
    }
    return temporary.string();
  }
  throw Error(path, "cannot write: no free temporary name beside it");
}

void renameInto(const std::string& temporary, const std::string& resolved,
                const std::string& path) {
  if (std::rename(temporary.c_str(), resolved.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw Error(path, "cannot write: " + reason(error));
  }
}

}  // namespace

std::string describeFileType(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) return "";
  return typeName(info.st_mode);
}

std::uint64_t checkReadable(const std::string& path, std::uint64_t max_bytes, const char* what) {
  std::uint64_t size = 0;
  Descriptor file{openChecked(path, max_bytes, what, &size)};
  return size;
}

std::vector<std::uint8_t> readFileBytes(const std::string& path, std::uint64_t max_bytes,
                                        const char* what) {
  std::uint64_t size = 0;
  Descriptor file{openChecked(path, max_bytes, what, &size)};
  std::vector<std::uint8_t> bytes;
  reserveLarge(bytes, static_cast<std::size_t>(size));
  bytes.resize(static_cast<std::size_t>(size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(file.fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) failRead(path, errno);
    if (n == 0) break;  // shrank while being read: what is there
    done += std::size_t(n);
  }
  bytes.resize(done);
  return bytes;
}

std::string readFileText(const std::string& path, std::uint64_t max_bytes, const char* what) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path, max_bytes, what);
  return std::string(bytes.begin(), bytes.end());
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat x, y;
  if (::stat(a.c_str(), &x) != 0 || ::stat(b.c_str(), &y) != 0) return false;
  return x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

void refuseOverwritingInputs(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs) {
    if (!input.empty() && sameFile(output, input)) {
      throw Error(output, "output is the input (" + input + "); nothing was written");
    }
  }
}

void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  StagedFiles file;
  file.add(path, bytes);
  file.commit();
}

StagedFiles::~StagedFiles() {
  for (const Staged& file : staged_) {
    if (!file.temporary.empty()) ::unlink(file.temporary.c_str());
  }
}

void refuseReplacingInputsRead(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return;
  const std::string input = inputsRead().find(info);
  if (!input.empty()) {
    throw Error(path, "output is an input of this command (" + input + "); nothing was written");
  }
}

void allowReplacingInput(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) == 0) inputsRead().forget(info);
}

void StagedFiles::add(const std::string& path, std::vector<std::uint8_t> bytes) {
  if (path.empty()) throw Error("", "an output path is empty");
  refuseReplacingInputsRead(path);
  const fs::path resolved = followLinks(path);
  mode_t mode = 0;
  Staged staged{"", path, resolved.string(), {}};
  if (classifyTarget(path, resolved, &mode) == TargetKind::WriteInto) {
    staged.direct_bytes = std::move(bytes);
  } else {
    staged.temporary = writeTemporary(path, resolved, mode, bytes);
  }
  staged_.push_back(std::move(staged));
}

void StagedFiles::commit() {
  // Renames cannot all be undone once some are done; they are the last and least likely step.
  std::vector<Staged> staged = std::move(staged_);
  staged_.clear();
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      if (staged[i].temporary.empty()) {
        writeInto(staged[i].target, staged[i].resolved, staged[i].direct_bytes);
      } else {
        renameInto(staged[i].temporary, staged[i].resolved, staged[i].target);
      }
    } catch (...) {
      for (std::size_t j = i + 1; j < staged.size(); ++j) {
        if (!staged[j].temporary.empty()) ::unlink(staged[j].temporary.c_str());
      }
      throw;
    }
  }
}

MadeFolders::~MadeFolders() {
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
    std::error_code ec;
    fs::remove_all(*it, ec);
  }
}

void MadeFolders::make(const std::string& folder) {
  std::vector<fs::path> missing;
  for (fs::path at = folder; !at.empty(); at = at.parent_path()) {
    std::error_code ec;
    const fs::file_status status = fs::status(at, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status)) {
        throw Error(at.string(), "is " + describeFileType(at.string()) +
                                     ", not a folder: " + what_ + " cannot go there");
      }
      break;
    }
    missing.push_back(at);
    if (at == at.parent_path()) break;  // the root
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code ec;
    if (fs::create_directory(*it, ec)) {
      made_.push_back(it->string());
    } else if (ec) {
      throw Error(it->string(), "cannot create a folder for " + what_ + ": " + ec.message());
    }
  }
}

}  // namespace phong
