#include "granmovie/files/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <system_error>
#include <tuple>
#include <utility>

namespace granmovie::files {
namespace {

std::string reason(int error) { return std::strerror(error); }

// The folder a name is in, as a path stat(2) can take ("" -> ".").
std::filesystem::path folder_of(const std::filesystem::path& path) {
  const auto parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

// PATH with its last component's symbolic links followed, link by link (the
// last may name a file not made yet); the folders on the way are the kernel's.
std::filesystem::path follow_links(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    if (hops == 40) throw FileError(path.string() + ": too many levels of symbolic links");
    std::error_code error;
    const auto next = std::filesystem::read_symlink(p, error);
    if (error) throw FileError(path.string() + ": cannot read the symbolic link: " + error.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
}

std::string kind_of(mode_t mode) {
  if (S_ISREG(mode)) return {};
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::optional<FileIdentity> identity_of(const std::filesystem::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) return FileIdentity{st.st_dev, st.st_ino, {}};
  // Not made yet (or a link to a name not made yet): the nearest folder that
  // exists, and the rest of the name below it (folders not made yet included).
  const std::filesystem::path target = follow_links(path);
  std::filesystem::path rest = target.filename();
  for (std::filesystem::path folder = folder_of(target);; folder = folder_of(folder)) {
    if (stat(folder.c_str(), &st) == 0) return FileIdentity{st.st_dev, st.st_ino, rest.lexically_normal().string()};
    if (!folder.has_relative_path() || folder == ".") return std::nullopt;
    rest = folder.filename() / rest;
  }
}

std::string special_kind(const std::filesystem::path& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return {};
  return kind_of(st.st_mode);
}

std::filesystem::path output_target(const std::filesystem::path& path) {
  if (path.empty() || !path.has_filename()) throw FileError(path.string() + ": expected a file name, got a folder");
  const std::filesystem::path target = follow_links(path);
  const std::string kind = special_kind(target);
  if (kind == "a folder") throw FileError(path.string() + ": is a folder; expected a file name");
  if (!kind.empty())
    throw FileError(path.string() + ": not a regular file (" + kind + "); granmovie writes and replaces regular files only");
  return target;
}

void CommandFiles::input(std::string role, const std::filesystem::path& path) {
  inputs_.push_back({std::move(role), path});
}

void CommandFiles::output(std::string role, const std::filesystem::path& path) {
  outputs_.push_back({std::move(role), path});
}

void CommandFiles::temporary(std::string role, const std::filesystem::path& path) {
  temporaries_.push_back({std::move(role), path});
}

void CommandFiles::check() const {
  // Each identity once, with the first entry that has it: O(n log n), for
  // the thousands of images of `render --all`.
  using Key = std::tuple<dev_t, ino_t, std::string>;
  std::map<Key, const Entry*> inputs;
  for (const auto& i : inputs_)
    if (const auto id = identity_of(i.path)) inputs.emplace(Key{id->device, id->inode, id->new_name}, &i);
  std::map<Key, const Entry*> outputs;
  for (const auto& o : outputs_) {
    try {
      output_target(o.path);
    } catch (const FileError& e) {
      throw FileError(o.role + " " + e.what());
    }
    const auto id = identity_of(o.path);
    if (!id) continue;
    const Key key{id->device, id->inode, id->new_name};
    if (const auto read = inputs.find(key); read != inputs.end())
      throw FileError(o.role + " " + o.path.string() + " is the same file as " + read->second->role + " " +
                      read->second->path.string() + ": writing it would destroy what is read; choose another name");
    if (const auto [earlier, added] = outputs.emplace(key, &o); !added)
      throw FileError(earlier->second->role + " " + earlier->second->path.string() + " and " + o.role + " " +
                      o.path.string() + " name the same file: give them different names");
  }
  // A temporary name is cleared, never followed: a link there is the name's
  // own (its folder and name), a file there is that file. An output that is
  // a link has that name too (the same name cannot be both).
  const auto own_identity = [](const std::filesystem::path& path) -> std::optional<FileIdentity> {
    struct stat st {};
    if (lstat(path.c_str(), &st) == 0 && !S_ISLNK(st.st_mode)) return FileIdentity{st.st_dev, st.st_ino, {}};
    if (stat(folder_of(path).c_str(), &st) == 0) return FileIdentity{st.st_dev, st.st_ino, path.filename().string()};
    return identity_of(path);  // its folder is not made yet
  };
  for (const auto& o : outputs_) {
    struct stat st {};
    if (lstat(o.path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) continue;
    if (const auto id = own_identity(o.path)) outputs.emplace(Key{id->device, id->inode, id->new_name}, &o);
  }
  for (const auto& t : temporaries_) {
    const auto id = own_identity(t.path);
    if (!id) continue;
    const Key key{id->device, id->inode, id->new_name};
    if (const auto read = inputs.find(key); read != inputs.end())
      throw FileError(t.role + " " + t.path.string() + " is the same file as " + read->second->role + " " +
                      read->second->path.string() + ": it would be removed; choose another name");
    if (const auto [earlier, added] = outputs.emplace(key, &t); !added)
      throw FileError(earlier->second->role + " " + earlier->second->path.string() + " and " + t.role + " " +
                      t.path.string() + " name the same file: give them different names");
  }
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.release();
  }
  return *this;
}

UniqueFd::~UniqueFd() { close(); }

int UniqueFd::release() { return std::exchange(fd_, -1); }

int UniqueFd::close() {
  if (fd_ < 0) return 0;
  const int code = ::close(std::exchange(fd_, -1));
  return code == 0 ? 0 : errno;
}

void clear_for_new_file(const std::filesystem::path& path) {
  struct stat st {};
  if (lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw FileError(path.string() + ": " + reason(errno));
  }
  if (!S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
    throw FileError(path.string() + ": the name of a temporary file is taken by " + kind_of(st.st_mode) +
                    "; remove it or choose another output name");
  if (unlink(path.c_str()) != 0 && errno != ENOENT)
    throw FileError(path.string() + ": cannot remove the stale temporary file: " + reason(errno));
}

UniqueFd create_new_file(const std::filesystem::path& path, bool read_too) {
  const int flags = (read_too ? O_RDWR : O_WRONLY) | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
  for (int tries = 0;; ++tries) {
    clear_for_new_file(path);
    const int fd = open(path.c_str(), flags, 0666);
    if (fd >= 0) return UniqueFd(fd);
    // Made again between the unlink and the open (another process): once more.
    if (errno != EEXIST || tries == 1) throw FileError(path.string() + ": cannot create: " + reason(errno));
  }
}

std::filesystem::path partial_name(const std::filesystem::path& target) {
  return target.parent_path() / (target.stem().string() + ".partial" + target.extension().string());
}

void sync_to_disk(const std::filesystem::path& path) {
  UniqueFd fd(open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  if (!fd || fsync(fd.get()) != 0) throw FileError(path.string() + ": cannot flush to disk: " + reason(errno));
}

void move_into_place(const std::filesystem::path& temporary, const std::filesystem::path& target, bool durable) {
  if (durable) sync_to_disk(temporary);
  if (std::rename(temporary.c_str(), target.c_str()) != 0)
    throw FileError(target.string() + ": cannot rename " + temporary.string() + " into place: " + reason(errno));
  if (durable) {
    // The folder's entry too; some file systems cannot sync a folder (EINVAL).
    UniqueFd folder(open(folder_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (folder && fsync(folder.get()) != 0 && errno != EINVAL && errno != EROFS)
      throw FileError(target.string() + ": cannot flush its folder to disk: " + reason(errno));
  }
}

}  // namespace granmovie::files
