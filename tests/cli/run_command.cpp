#include "run_command.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <stdexcept>

namespace morphcheck::testing {

namespace {

std::string drain(int fd) {
  std::string out;
  std::array<char, 4096> buffer{};
  for (ssize_t n; (n = ::read(fd, buffer.data(), buffer.size())) > 0;) out.append(buffer.data(), static_cast<std::size_t>(n));
  return out;
}

/// stdout_path: null, captured; empty, closed; else opened for writing.
CommandResult run(const std::vector<std::string>& args, const std::string* stdout_path) {
  // Output goes to temporary files, not pipes, so a chatty child can never
  // block on a full pipe while we wait for it.
  char out_name[] = "/tmp/morphcheck_out_XXXXXX";
  char err_name[] = "/tmp/morphcheck_err_XXXXXX";
  const int out_fd = ::mkstemp(out_name);
  const int err_fd = ::mkstemp(err_name);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("mkstemp failed");
  std::vector<std::string> argv_strings{MORPHCHECK_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(out_fd, STDOUT_FILENO);
    if (stdout_path != nullptr && stdout_path->empty()) ::close(STDOUT_FILENO);
    if (stdout_path != nullptr && !stdout_path->empty()) {
      const int fd = ::open(stdout_path->c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      ::dup2(fd, STDOUT_FILENO);
    }
    ::dup2(err_fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ::lseek(out_fd, 0, SEEK_SET);
  ::lseek(err_fd, 0, SEEK_SET);
  result.out = drain(out_fd);
  result.err = drain(err_fd);
  ::close(out_fd);
  ::close(err_fd);
  ::unlink(out_name);
  ::unlink(err_name);
  return result;
}

}  // namespace

CommandResult run_morphcheck(const std::vector<std::string>& args) { return run(args, nullptr); }

CommandResult run_morphcheck_with_stdout(const std::vector<std::string>& args, const std::string& stdout_path) {
  return run(args, &stdout_path);
}

}  // namespace morphcheck::testing
