// interrupt.cpp - SIGINT, SIGTERM or SIGHUP during a run leave the outputs as they were.
//
// The signals are blocked in every thread (main blocks them before any other thread exists,
// and threads inherit the mask) and taken by one thread waiting in sigwait(), so the cleanup
// runs as ordinary code, not inside a signal handler, and may take the writers' lock: it
// removes the temporaries of the writes in progress (waiting for a rename in progress to
// end), then restores the default action and raises the signal again, so the process dies
// of it and the parent sees that (a shell shows 130 or 143). A signal the parent set to be
// ignored (a script's `cmd &` ignores SIGINT) is left alone: Linux keeps a blocked signal
// pending even when it is ignored, so blocking it would make sigwait() take it.
#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "commands.hpp"
#include "dt3/io.hpp"

namespace dt3::cli {
namespace {

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction now {};
    if (sigaction(sig, nullptr, &now) == 0 && now.sa_handler == SIG_IGN) continue;
    sigaddset(&set, sig);
  }
  return set;
}

[[noreturn]] void die_of(int sig) {
  std::signal(sig, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, sig);
  pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  std::raise(sig);
  ::_exit(128 + sig);  // only if the default action did not end the process
}

}  // namespace

void install_interrupt_cleanup() {
  const sigset_t set = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    if (sigwait(&set, &sig) != 0) return;
    abandon_writes_in_progress();
    die_of(sig);
  }).detach();
}

}  // namespace dt3::cli
