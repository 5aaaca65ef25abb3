// interrupt_cli_test.cpp - SIGINT or SIGTERM during `dt3 triangulate -o` leaves the previous
// outputs byte-identical and no temporary file, and the process dies of the signal (a shell
// shows 130 / 143). Once while it computes, once while it writes the new files.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "dt3/generate.hpp"
#include "dt3/io.hpp"
#include "io/io_test_util.hpp"

namespace dt3 {
namespace {

using test::ScratchDir;
using Clock = std::chrono::steady_clock;

// Starts `dt3 args...` in dir with default signal handling (whatever the test runner set),
// output to files outside dir.
pid_t spawn_dt3(const ScratchDir& dir, const ScratchDir& logs, std::vector<std::string> args) {
  args.insert(args.begin(), DT3_CLI_PATH);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::string out = logs.file("out"), err = logs.file("err");
  pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || ::chdir(dir.path().c_str()) != 0) ::_exit(126);
    ::dup2(o, 1);
    ::dup2(e, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// Resident bytes of a live process (0 once it is gone).
std::size_t resident_bytes(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/statm");
  std::size_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

bool exited(pid_t pid, int* status) { return ::waitpid(pid, status, WNOHANG) == pid; }

// Polls until ready() (then returns true) or the child exits or a minute passes.
template <class Ready>
bool wait_for(pid_t pid, int* status, Ready ready) {
  auto until = Clock::now() + std::chrono::minutes(1);
  while (Clock::now() < until) {
    if (ready()) return true;
    if (exited(pid, status)) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return false;
}

struct OldOutputs {
  ScratchDir dir, logs;
  std::vector<std::string> old = {"old node\n", "old ele\n", "old neigh\n"};
  const char* exts[3] = {".node", ".ele", ".neigh"};

  explicit OldOutputs(std::size_t n) {
    std::vector<double> xyz = generate_points(Distribution::kUniform, n, 17);
    write_points(dir.file("in.npy"), xyz.data(), n);
    for (int i = 0; i < 3; ++i) test::write_bytes(dir.file(std::string("m") + exts[i]), old[i]);
  }
  void expect_untouched() const {
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(test::read_bytes(dir.file(std::string("m") + exts[i])), old[i]) << exts[i];
    std::vector<std::string> e = dir.entries();
    std::sort(e.begin(), e.end());
    EXPECT_EQ(e, (std::vector<std::string>{"in.npy", "m.ele", "m.neigh", "m.node"}));
  }
};

void expect_killed_by(int status, int sig, const ScratchDir& logs) {
  ASSERT_TRUE(WIFSIGNALED(status))
      << "exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ": "
      << test::read_bytes(logs.file("err"));
  EXPECT_EQ(WTERMSIG(status), sig);  // a shell reports 128 + sig: 130 for SIGINT, 143 for SIGTERM
}

// Signals the run once its triangulation is under way: resident memory well past the input.
void interrupt_while_computing(int sig) {
  const std::size_t n = 500000;
  OldOutputs s(n);
  pid_t pid =
      spawn_dt3(s.dir, s.logs, {"triangulate", "in.npy", "-o", "m.ele", "--stats", "s.json"});
  ASSERT_GT(pid, 0);
  int status = 0;
  bool busy = wait_for(pid, &status, [&] { return resident_bytes(pid) > 4 * 24 * n; });
  ASSERT_TRUE(busy) << "the run ended before it got under way: "
                    << test::read_bytes(s.logs.file("err"));
  ::kill(pid, sig);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  expect_killed_by(status, sig, s.logs);
  s.expect_untouched();
}

// Signals the run as soon as the first temporary output exists, i.e. while it writes.
void interrupt_while_writing(int sig) {
  OldOutputs s(50000);
  pid_t pid = spawn_dt3(s.dir, s.logs, {"triangulate", "in.npy", "-o", "m.ele", "-t", "1"});
  ASSERT_GT(pid, 0);
  const std::string temp = s.dir.file("m.node.tmp." + std::to_string(pid));
  int status = 0;
  bool writing = wait_for(pid, &status, [&] { return std::filesystem::exists(temp); });
  ASSERT_TRUE(writing) << "never saw " << temp << ": " << test::read_bytes(s.logs.file("err"));
  ::kill(pid, sig);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  expect_killed_by(status, sig, s.logs);
  s.expect_untouched();
}

TEST(CliInterrupt, SigintWhileComputingKeepsTheOldOutputs) { interrupt_while_computing(SIGINT); }
TEST(CliInterrupt, SigtermWhileComputingKeepsTheOldOutputs) { interrupt_while_computing(SIGTERM); }
TEST(CliInterrupt, SigintWhileWritingKeepsTheOldOutputs) { interrupt_while_writing(SIGINT); }
TEST(CliInterrupt, SigtermWhileWritingKeepsTheOldOutputs) { interrupt_while_writing(SIGTERM); }

TEST(CliInterrupt, SignalIgnoredByTheParentStaysIgnored) {
  // A job started with SIGINT ignored (as `cmd &` in a script) must not die of Ctrl-C.
  OldOutputs s(3000);
  auto old = std::signal(SIGINT, SIG_IGN);
  pid_t pid = ::fork();
  if (pid == 0) {
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    int quiet = ::open("/dev/null", O_WRONLY);
    if (quiet < 0 || ::chdir(s.dir.path().c_str()) != 0) ::_exit(126);
    ::dup2(quiet, 1);
    ::kill(::getpid(), SIGSTOP);  // the parent sends SIGINT, then SIGCONT
    ::execl(DT3_CLI_PATH, DT3_CLI_PATH, "triangulate", "in.npy", "-o", "m.ele", nullptr);
    ::_exit(127);
  }
  std::signal(SIGINT, old);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, WUNTRACED), pid);
  ASSERT_TRUE(WIFSTOPPED(status));
  ::kill(pid, SIGCONT);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(pid, SIGINT);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(test::read_bytes(s.dir.file("m.ele")), s.old[1]);  // the run completed
}

}  // namespace
}  // namespace dt3
