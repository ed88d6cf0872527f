#include "standard_streams.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace morphcheck::cli {

void reserve_standard_descriptors() {
  for (int fd = STDIN_FILENO; fd <= STDERR_FILENO; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // open returns the lowest free number, which is fd itself here.
    const int opened = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (opened >= 0 && opened != fd) ::close(opened);
  }
}

std::string standard_output_error() {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return {};
  if (error != 0) return std::strerror(error);
  // A write that failed earlier left only ferror behind, not its errno: ask
  // the descriptor again (the output is broken already, so a stray newline
  // written by a write that works again costs nothing).
  if (::write(STDOUT_FILENO, "\n", 1) < 0) return std::strerror(errno);
  return "a write failed";
}

}  // namespace morphcheck::cli
