#include "interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>

namespace morphcheck::cli {

namespace {

// A lock-free atomic is safe to store from a signal handler.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

struct sigaction g_old_int {};
struct sigaction g_old_term {};

extern "C" void on_signal(int) {
  g_interrupted.store(true);
  constexpr char kNote[] = "\nmorphcheck: interrupted: stopping the search (a second signal ends at once)\n";
  // write(2) is async-signal-safe; stdio is not.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kNote, sizeof kNote - 1);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  ::sigaction(SIGINT, &action, &g_old_int);
  ::sigaction(SIGTERM, &action, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() { return &g_interrupted; }

}  // namespace morphcheck::cli
