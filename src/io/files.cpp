/// @file files.cpp
/// Files replaced as a whole: write, check, fsync, rename.
#include "mrmps/io/files.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "mrmps/errors.hpp"

namespace mrmps {
namespace {

std::string reason() { return std::strerror(errno); }

/// Write all of `text` to the open descriptor fd; false (errno set) on a short or failed write.
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RunError("cannot rename " + tmp + " to " + path + ": " + reason());
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot write " + path + ": " + reason());
  const bool ok = write_all(fd, text) && ::fsync(fd) == 0;
  const std::string why = ok ? "" : reason();
  const bool closed = ::close(fd) == 0;
  if (!ok || !closed) {
    const std::string msg = "cannot write " + path + ": " + (ok ? reason() : why);
    ::unlink(tmp.c_str());
    throw RunError(msg);
  }
  commit_file(tmp, path);
}

void overwrite_small_file(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw RunError("cannot write " + path + ": " + reason());
  const bool ok = ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size()) &&
                  ::ftruncate(fd, static_cast<off_t>(text.size())) == 0 && ::fsync(fd) == 0;
  const std::string why = ok ? "" : reason();
  ::close(fd);
  if (!ok) throw RunError("cannot write " + path + ": " + why);
}

void require_space(const std::string& path, double bytes) {
  const std::string dir = path.substr(0, path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/'));
  struct statvfs fs;
  if (::statvfs(dir.empty() ? "." : dir.c_str(), &fs) != 0) return;  // unknown: the write will tell
  const double free_bytes = double(fs.f_bavail) * double(fs.f_frsize);
  if (free_bytes >= bytes) return;
  char msg[160];
  std::snprintf(msg, sizeof msg, " (about %.3g MB needed, %.3g MB free)", bytes / 1e6, free_bytes / 1e6);
  throw RunError("cannot write " + path + ": " + std::strerror(ENOSPC) + msg);
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RunError("cannot open " + path + ": " + reason());
  const bool ok = ::fsync(fd) == 0;
  const std::string why = ok ? "" : reason();
  ::close(fd);
  if (!ok) throw RunError("cannot write " + path + ": " + why);
}

}  // namespace mrmps
