// atomic_file.hpp - buffered output that appears at its path only once it is complete.
//
// Bytes go to "<path>.tmp.<pid>" in the same directory (so the final rename stays on one file
// system and is atomic) and commit() renames that over <path>. Any failure, or destruction
// before commit(), removes the temporary, so a reader never sees a partial file.
//
// Every temporary is listed in a process-wide registry from before it is created until it is
// renamed or removed, so abandon_writes_in_progress() (dt3/io.hpp) can remove them all when
// the process is interrupted; renames hold the registry's lock, so an interruption sees each
// file either still temporary or already in place, never half way.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace dt3::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws kIo when the temporary cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void put(std::string_view s);
  void put_char(char c) {
    *room(1) = c;
    ++used_;
  }
  // Shortest decimal text that reads back to the same double (what %.17g guarantees, shorter).
  void put_double(double v) { advance(std::to_chars(room(32), buf_.get() + kCapacity, v).ptr); }
  void put_int(std::int64_t v) { advance(std::to_chars(room(24), buf_.get() + kCapacity, v).ptr); }
  // Large binary blocks skip the buffer.
  void put_raw(const void* data, std::size_t size);
  // Flushes, closes and renames over the final path; throws kIo naming that path.
  void commit();
  // Flushes and closes, keeping the temporary for commit_all(); throws kIo naming the path.
  void finish();
  // Renames finished files over their paths as one step: none is renamed unless every target
  // can take it (a directory cannot), and if a rename still fails the files already renamed
  // are removed again, so the set is never a mix of old and new. Throws kIo naming the file.
  static void commit_all(AtomicFile* const* files, std::size_t count);

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

 private:
  static constexpr std::size_t kCapacity = std::size_t{1} << 20;

  char* room(std::size_t need) {
    if (kCapacity - used_ < need) flush();
    return buf_.get() + used_;
  }
  void advance(char* end) { used_ = static_cast<std::size_t>(end - buf_.get()); }
  void flush();
  void write_all(const char* data, std::size_t size);
  [[noreturn]] void fail(const char* action, int err);
  void discard() noexcept;

  std::string path_;
  std::string temp_;
  int fd_ = -1;
  bool pending_ = true;  // the temporary exists (or is about to) and is not renamed yet
  std::unique_ptr<char[]> buf_;
  std::size_t used_ = 0;
};

}  // namespace dt3::io
