#include "atomic_write.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "text_escape.hpp"

namespace morphcheck::cli {

namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& reason) {
  throw OutputError(fmt::format("cannot write {}: {}", escape_text(path.string()), reason));
}

/// Writes everything, retrying short writes and EINTR; false with errno set on failure.
bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

/// The path names the file open as descriptor fd (the same device and inode).
bool is_descriptor(const std::filesystem::path& path, int fd) {
  struct stat named {};
  struct stat open {};
  return ::stat(path.c_str(), &named) == 0 && ::fstat(fd, &open) == 0 && named.st_dev == open.st_dev &&
         named.st_ino == open.st_ino;
}

mode_t current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  if (path == "-") {
    std::fflush(stdout);  // what was printed through stdio comes first
    if (!write_all(STDOUT_FILENO, content)) fail("standard output", std::strerror(errno));
    return;
  }
  if (path.empty()) fail(path, "empty file name");
  // A path that is this process's standard output or error (/dev/stdout
  // when stdout is redirected to a file, /proc/self/fd/1) is written
  // through that descriptor: renaming over it would replace the link, or
  // the file the shell opened, and the redirection would get nothing.
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    if (is_descriptor(path, fd)) {
      if (fd == STDOUT_FILENO) std::fflush(stdout);
      if (!write_all(fd, content)) fail(path, std::strerror(errno));
      return;
    }
  }

  // An existing target that is not a regular file is written in place.
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode)) {
    if (S_ISDIR(target.st_mode)) fail(path, "it is a directory");
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) fail(path, std::strerror(errno));
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || S_ISREG(opened.st_mode)) {
      // Replaced by a regular file between stat and open: never write a
      // regular file in place, it could be left half-written.
      ::close(fd);
      fail(path, "the file changed while it was opened");
    }
    const bool ok = write_all(fd, content);
    const int saved = errno;
    ::close(fd);
    if (!ok) fail(path, std::strerror(saved));
    return;
  }

  // Same directory as the target, so the rename never crosses file systems.
  // mkstemp opens with O_CREAT | O_EXCL under a random name: nothing planted
  // there in advance (a symlink above all) is ever followed or reused.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) fail(path, std::strerror(errno));
  auto abandon = [&](int error) {
    ::close(fd);
    ::unlink(temp.c_str());
    fail(path, std::strerror(error));
  };
  // mkstemp makes the file 0600; a trace is an ordinary output file.
  if (::fchmod(fd, 0666 & ~current_umask()) != 0) abandon(errno);
  if (!write_all(fd, content)) abandon(errno);
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) abandon(errno);
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, std::strerror(error));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    fail(path, std::strerror(error));
  }
}

}  // namespace morphcheck::cli
