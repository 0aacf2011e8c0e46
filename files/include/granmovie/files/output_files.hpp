#pragma once
// Output files written the way coreutils' install and rsync write them, so
// that no command of granmovie destroys a file it was not asked to make:
//
// - Who a file is: its device and inode (stat(2), symbolic links followed),
//   never its spelling: "x/../R.h5", a symbolic link to R.h5 and a hard link
//   to it are all R.h5. A file not made yet is its folder's identity and its
//   name. A command lists what it reads and what it writes (CommandFiles) and
//   checks them before anything is written: an output that is an input, or
//   two outputs that are one file, are refused naming both.
// - What may be replaced: regular files only. A folder, a FIFO, a device or a
//   socket under an output's name is refused, --force or not (writing into a
//   FIFO blocks until a reader comes; into a device, destroys what it holds).
// - An output that is a symbolic link is written through it (as cp does): the
//   file it names is replaced, the link kept.
// - Temporary and partial files are new files: made with O_CREAT | O_EXCL |
//   O_NOFOLLOW in the target's folder, then renamed into place. Whatever was
//   at a temporary name (a stale partial file, a planted symbolic link) is
//   unlinked first, never followed or truncated: an unlink removes a name,
//   never the data of a file that has another.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace granmovie::files {

// Every failure of this library; the message names the file (and, for a
// clash, both roles).
struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file as the kernel knows it. For a name not made yet: the device and
// inode of the nearest folder that exists, and the rest of the name below it
// (so "./a.png" and "a.png", or "new/a.png" twice, compare equal).
struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  std::string new_name;  // empty: the file exists
  bool operator==(const FileIdentity&) const = default;
};

// The identity of what PATH names, or nothing when no folder of it exists
// (it cannot then be any other file).
std::optional<FileIdentity> identity_of(const std::filesystem::path& path);

// "a FIFO", "a folder", "a character device", ... for a file that is not
// regular; empty for a regular file or a name not made yet.
std::string special_kind(const std::filesystem::path& path);

// Where an output named by the user is written: through symbolic links to the
// file they name (the last link may name a file not made yet). Throws
// FileError when PATH names a folder (or ends in one) or a special file, or
// when its links loop.
std::filesystem::path output_target(const std::filesystem::path& path);

// The files one command reads and writes, checked before it writes anything.
// Roles are the words a message uses: "the run file", "-o", "output.snapshot".
class CommandFiles {
 public:
  void input(std::string role, const std::filesystem::path& path);
  void output(std::string role, const std::filesystem::path& path);
  // A temporary or partial name, made new (never written through): the name
  // itself, not a file a link there points to, must not be another entry.
  void temporary(std::string role, const std::filesystem::path& path);
  // Throws FileError when an output is not a regular file where it exists,
  // is the same file as an input, or as another output.
  void check() const;

 private:
  struct Entry {
    std::string role;
    std::filesystem::path path;
  };
  std::vector<Entry> inputs_, outputs_, temporaries_;
};

// An open file descriptor, closed by the destructor (errors of that close
// are not reported: call close() to know them).
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  ~UniqueFd();
  int get() const { return fd_; }
  int release();
  // Closes the file; returns errno's value of a failed close (0: closed).
  int close();
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Makes PATH free for an exclusive create: a regular file or a symbolic link
// there is unlinked (never followed); a folder or special file is refused.
void clear_for_new_file(const std::filesystem::path& path);
// A new, empty file at PATH (cleared first), opened write-only (or read and
// write) with O_CREAT | O_EXCL | O_NOFOLLOW, mode 0666 less the umask.
UniqueFd create_new_file(const std::filesystem::path& path, bool read_too = false);

// The temporary name of TARGET's partial file, in TARGET's folder:
// "dir/clip.mp4" -> "dir/clip.partial.mp4" (the extension kept, so that
// programs that choose a format by it still do).
std::filesystem::path partial_name(const std::filesystem::path& target);

// Renames TEMPORARY (made by this program) onto TARGET. With durable, the
// data is forced to disk first and the folder after, so that a crash never
// leaves a renamed file whose data the kernel had not written.
void move_into_place(const std::filesystem::path& temporary, const std::filesystem::path& target, bool durable = false);
// fsync(2) of a file (by name, opened read-only without following a link).
void sync_to_disk(const std::filesystem::path& path);

// A partial file's name, removed by the destructor unless renamed() was
// called: a write that fails half way (a full disk, an exception) leaves no
// part of itself behind.
class RemoveUnlessRenamed {
 public:
  explicit RemoveUnlessRenamed(std::filesystem::path path) : path_(std::move(path)) {}
  RemoveUnlessRenamed(const RemoveUnlessRenamed&) = delete;
  RemoveUnlessRenamed& operator=(const RemoveUnlessRenamed&) = delete;
  ~RemoveUnlessRenamed() {
    std::error_code ignored;
    if (!renamed_) std::filesystem::remove(path_, ignored);
  }
  void renamed() { renamed_ = true; }

 private:
  std::filesystem::path path_;
  bool renamed_ = false;
};

}  // namespace granmovie::files
