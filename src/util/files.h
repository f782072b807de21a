// The one reader and the one writer of every file the program touches (scenes, lessons, models,
// buffers, images, shaders, PNGs). Both say what is wrong in the project's one-line form,
// phong::Error("<path>", "<what>"): no OS or library text reaches the user raw.
//
// Reading checks what the path is before a byte is read: a regular file (after symbolic links),
// within the caller's size limit. A FIFO, a device, a folder or a symlink loop is refused by name,
// never read (a FIFO would block forever, /dev/zero would never end).
//
// Every regular file read is remembered (by device and inode) for the rest of the process, and
// the writer refuses to replace any of them: "output is an input of this command (<input>)".
// Only a document's own save (the viewer's Ctrl+S onto the scene it opened, when asked to) says
// so first, with allowReplacingInput.
//
// Writing is atomic: the bytes go to a temporary beside the target, then rename() puts them in
// place, so a reader never sees half a file and a failure leaves the old file as it was. Only a
// regular file (or nothing) is ever replaced: a symbolic link is written through to its target;
// a character device or a FIFO (`-o /dev/null`) is written into directly, never replaced by a file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phong {

constexpr std::uint64_t kMiB = std::uint64_t(1) << 20;

// What `path` is, in words a message can use: "a folder", "a FIFO", "a character device",
// "a block device", "a socket", "a regular file"; "" when it does not exist.
std::string describeFileType(const std::string& path);

// Throws unless `path` is a regular file of at most `max_bytes`; returns its size. Messages:
// "not found", "is a folder", "is not a regular file (a FIFO)", "too many levels of symbolic
// links", "is larger than N MiB, the limit for <what>", "cannot read: <reason>".
std::uint64_t checkReadable(const std::string& path, std::uint64_t max_bytes, const char* what);

// The whole file, after checkReadable's checks (on the opened file itself: no race between the
// check and the read). `what` names the kind of file in the size message ("scene files").
std::vector<std::uint8_t> readFileBytes(const std::string& path, std::uint64_t max_bytes,
                                        const char* what);
std::string readFileText(const std::string& path, std::uint64_t max_bytes, const char* what);

// True when both paths name one existing file (the same inode, through any link or "..").
bool sameFile(const std::string& a, const std::string& b);

// Throws Error(output, "output is the input (<input>)") when writing `output` would overwrite one
// of `inputs`. Run before anything is written.
void refuseOverwritingInputs(const std::string& output, const std::vector<std::string>& inputs);

// Throws Error(path, "output is an input of this command (<input>)") when `path` is a regular
// file this process has read. StagedFiles::add and writeFileAtomic call it; commands call it
// (or refuseOverwritingInputs) before the work, for an early error.
void refuseReplacingInputsRead(const std::string& path);

// `path` (a file read earlier) may be replaced from now on: a saved document over its own file.
void allowReplacingInput(const std::string& path);

// Writes `bytes` to `path` atomically (see above). Throws phong::Error naming `path`; on failure
// the target is as it was and no temporary is left.
void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Several files, all or nothing: each is written to a temporary beside its target as it comes,
// and only commit() renames them into place. Destroyed without commit() (an error on the way),
// it removes its temporaries and leaves every target as it was. Device and FIFO targets are
// written at commit().
class StagedFiles {
 public:
  StagedFiles() = default;
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  void add(const std::string& path, std::vector<std::uint8_t> bytes);
  void commit();

 private:
  struct Staged {
    std::string temporary;  // "" for a target written into directly (a device, a FIFO)
    std::string target;     // the path given, for messages
    std::string resolved;   // where the bytes go: the target, or the file its links lead to
    std::vector<std::uint8_t> direct_bytes;
  };
  std::vector<Staged> staged_;
};

// The folders an output makes, removed again (with what was written into them) unless kept:
// a failure after them leaves the tree as it was. `what` names what goes there in errors
// ("the report", "the frames").
class MadeFolders {
 public:
  explicit MadeFolders(std::string what) : what_(std::move(what)) {}
  ~MadeFolders();
  MadeFolders(const MadeFolders&) = delete;
  MadeFolders& operator=(const MadeFolders&) = delete;

  // Makes `folder` and the parents it lacks. Throws when a part is a file, or on failure.
  void make(const std::string& folder);
  void keep() { made_.clear(); }

 private:
  std::string what_;
  std::vector<std::string> made_;
};

}  // namespace phong
