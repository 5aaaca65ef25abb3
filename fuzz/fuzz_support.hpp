// fuzz_support.hpp - what the fuzz targets share: a scratch file for the path-taking readers,
// the verdict on an exception, and a loud abort that libFuzzer records as a crash.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <string>
#include <vector>

#include "dt3/error.hpp"
#include "dt3/io.hpp"

namespace dt3::fuzz {

[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "dt3 fuzz: %s\n", why.c_str());
  std::abort();
}

// One file per process and target, rewritten for every input. The readers only take paths,
// and a real file exercises the same buffered read loop as production does. TMPDIR is
// honoured so parallel runs on one machine never share a name.
class ScratchFile {
 public:
  ScratchFile(const char* target, const char* extension) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/dt3-fuzz-" + std::to_string(::getpid()) +
            "-" + target + extension;
  }
  ~ScratchFile() { ::unlink(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) fail(path_ + ": cannot create: " + std::strerror(errno));
    std::size_t done = 0;
    while (done < size) {
      ssize_t got = ::write(fd, data + done, size - done);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) fail(path_ + ": cannot write: " + std::strerror(errno));
      done += static_cast<std::size_t>(got);
    }
    ::close(fd);
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Call from inside a catch block. A dt3::Error whose code is in `allowed` is a documented
// refusal and returns; any other dt3::Error, and any other exception at all, aborts.
inline void accept_only(std::initializer_list<ErrorCode> allowed) {
  try {
    throw;
  } catch (const Error& e) {
    for (ErrorCode code : allowed) {
      if (e.code() == code) return;
    }
    fail("dt3::Error with unexpected code " + std::to_string(e.exit_code()) + ": " + e.what());
  } catch (const std::exception& e) {
    fail(std::string("exception other than dt3::Error: ") + e.what());
  } catch (...) {
    fail("exception of unknown type");
  }
}

// What every point reader promises on success: 3n finite doubles, which the writer of the same
// format (shortest round-trip text, or raw '<f8') turns into a file that reads back bit for bit.
inline void expect_points_round_trip(const std::vector<double>& xyz, const std::string& out,
                                     PointFormat format) {
  if (xyz.size() % 3 != 0) fail("reader returned " + std::to_string(xyz.size()) + " doubles");
  for (double v : xyz) {
    if (!std::isfinite(v)) fail("reader returned a NaN or infinite coordinate");
  }
  std::vector<double> back;
  try {
    write_points(out, xyz.data(), xyz.size() / 3, format);
    back = read_points(out, format);
  } catch (const std::exception& e) {
    fail(std::string("round trip threw: ") + e.what());
  }
  // memcmp's pointers must not be null even for size 0, and an empty vector's may be.
  if (back.size() != xyz.size() ||
      (!xyz.empty() && std::memcmp(back.data(), xyz.data(), xyz.size() * sizeof(double)) != 0)) {
    fail("points differ after write and read back");
  }
}

}  // namespace dt3::fuzz
