// atomic_file.cpp - see atomic_file.hpp.
#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <vector>

#include "dt3/error.hpp"
#include "dt3/io.hpp"

namespace dt3::io {
namespace {

// The temporaries of this process that exist and are not renamed yet.
struct Registry {
  std::mutex mutex;
  std::vector<std::string> temps;
  bool abandoned = false;  // set by abandon_writes_in_progress(): no new file, no rename
};

Registry& registry() {
  static Registry r;  // never destroyed before a late interruption could need it
  return r;
}

void forget(Registry& r, const std::string& temp) {
  auto it = std::find(r.temps.begin(), r.temps.end(), temp);
  if (it != r.temps.end()) r.temps.erase(it);
}

[[noreturn]] void fail_abandoned(const std::string& path) {
  throw Error(ErrorCode::kIo, path + ": not written: the run was interrupted");
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)),
      temp_(path_ + ".tmp." + std::to_string(static_cast<long long>(::getpid()))),
      buf_(std::make_unique_for_overwrite<char[]>(kCapacity)) {
  Registry& r = registry();
  // Listed and created under the lock, so an interruption finds it either listed and
  // existing or not yet begun, never created but unlisted.
  std::lock_guard<std::mutex> lock(r.mutex);
  if (r.abandoned) fail_abandoned(path_);
  r.temps.reserve(r.temps.size() + 1);  // so the push_back below cannot throw
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    int err = errno;
    throw Error(ErrorCode::kIo, path_ + ": cannot create: " + std::strerror(err));
  }
  r.temps.push_back(temp_);
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!pending_) return;
  pending_ = false;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  ::unlink(temp_.c_str());
  forget(r, temp_);
}

void AtomicFile::fail(const char* action, int err) {
  discard();
  throw Error(ErrorCode::kIo, path_ + ": cannot " + action + ": " + std::strerror(err));
}

void AtomicFile::write_all(const char* data, std::size_t size) {
  if (fd_ < 0) throw Error(ErrorCode::kInternal, path_ + ": write after commit or failure");
  while (size > 0) {
    ssize_t done = ::write(fd_, data, size);
    if (done < 0) {
      if (errno == EINTR) continue;
      fail("write", errno);
    }
    data += done;
    size -= static_cast<std::size_t>(done);
  }
}

void AtomicFile::flush() {
  write_all(buf_.get(), used_);
  used_ = 0;
}

void AtomicFile::put(std::string_view s) {
  if (s.size() > kCapacity / 2) {
    put_raw(s.data(), s.size());
    return;
  }
  std::memcpy(room(s.size()), s.data(), s.size());
  used_ += s.size();
}

void AtomicFile::put_raw(const void* data, std::size_t size) {
  flush();
  write_all(static_cast<const char*>(data), size);
}

void AtomicFile::finish() {
  flush();
  int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("write", errno);
}

void AtomicFile::commit() {
  AtomicFile* self = this;
  commit_all(&self, 1);
}

void AtomicFile::commit_all(AtomicFile* const* files, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    if (files[i]->fd_ >= 0) files[i]->finish();
  Registry& r = registry();
  std::unique_lock<std::mutex> lock(r.mutex);
  if (r.abandoned) {
    lock.unlock();
    fail_abandoned(files[0]->path_);
  }
  for (std::size_t i = 0; i < count; ++i) {
    struct stat st {};
    if (::stat(files[i]->path_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
      lock.unlock();
      files[i]->fail("rename into place", EISDIR);  // the destructors remove the temporaries
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    AtomicFile& f = *files[i];
    if (std::rename(f.temp_.c_str(), f.path_.c_str()) != 0) {
      int err = errno;
      std::string undone;
      for (std::size_t j = 0; j < i; ++j) {  // no mix of old and new files
        ::unlink(files[j]->path_.c_str());
        undone += (undone.empty() ? "; removed " : ", ") + files[j]->path_;
      }
      lock.unlock();
      throw Error(ErrorCode::kIo, f.path_ + ": cannot rename into place: " + std::strerror(err) +
                                      undone);  // the destructor removes this temporary
    }
    f.pending_ = false;
    forget(r, f.temp_);
  }
}

}  // namespace dt3::io

namespace dt3 {

void abandon_writes_in_progress() {
  io::Registry& r = io::registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.abandoned = true;
  for (const std::string& temp : r.temps) ::unlink(temp.c_str());
  r.temps.clear();
}

}  // namespace dt3
