#include "interrupt.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <thread>

namespace morphcheck::cli {

namespace {

std::atomic<bool> g_interrupted{false};

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

/// Waits for the signals on its own thread. The first sets the flag; the
/// second gets its default action at once (the process ends), whatever the
/// other threads are blocked in.
void watch(const std::atomic<bool>* done) {
  const sigset_t set = stop_signals();
  const timespec tick{0, 100'000'000};
  while (!done->load()) {
    const int sig = ::sigtimedwait(&set, nullptr, &tick);
    if (sig < 0) continue;  // EAGAIN (the tick) or EINTR
    if (!g_interrupted.exchange(true)) {
      constexpr char kNote[] = "\nmorphcheck: interrupted: stopping the search (a second signal ends at once)\n";
      [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, kNote, sizeof kNote - 1);
      continue;
    }
    ::signal(sig, SIG_DFL);
    ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    ::raise(sig);
  }
}

}  // namespace

struct InterruptGuard::Watcher {
  sigset_t old_mask{};
  std::atomic<bool> done{false};
  std::thread thread;
};

InterruptGuard::InterruptGuard() : watcher_(std::make_unique<Watcher>()) {
  g_interrupted.store(false);
  // Blocked here, before any worker or Z3 thread starts (they inherit the
  // mask), so that only the watcher ever takes them: a library's own handler
  // (Z3 installs one for SIGINT during a query) never sees them.
  const sigset_t set = stop_signals();
  ::pthread_sigmask(SIG_BLOCK, &set, &watcher_->old_mask);
  watcher_->thread = std::thread(watch, &watcher_->done);
}

InterruptGuard::~InterruptGuard() {
  watcher_->done.store(true);
  watcher_->thread.join();
  ::pthread_sigmask(SIG_SETMASK, &watcher_->old_mask, nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() { return &g_interrupted; }

}  // namespace morphcheck::cli
