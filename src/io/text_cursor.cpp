// text_cursor.cpp - see text_cursor.hpp.
#include "io/text_cursor.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace dt3::io {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 22;

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// A file smaller than a chunk gets a buffer one byte larger than itself, so the first read
// already sees the end (a short read) and a 100-byte file does not cost a 4 MB allocation.
// Unknown sizes (pipes) and files that grow after the stat fall back on refill()'s doubling.
std::size_t initial_capacity(std::uint64_t size_hint) {
  return size_hint > 0 && size_hint < kChunk ? static_cast<std::size_t>(size_hint) + 1 : kChunk;
}

}  // namespace

std::string quote_bytes(const char* s, std::size_t n) {
  static const char kHex[] = "0123456789abcdef";
  std::string out = "'";
  std::size_t shown = n < 24 ? n : 24;
  for (std::size_t i = 0; i < shown; ++i) {
    auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  out += shown < n ? "...'" : "'";
  return out;
}

TextCursor::TextCursor(const std::string& path)
    : file_(path),
      buf_(std::make_unique_for_overwrite<char[]>(initial_capacity(file_.size_hint()))),
      capacity_(initial_capacity(file_.size_hint())) {
  data_end_ = next_ = buf_.get();
}

// Keeps the unread tail [next_, data_end_), moved to the front, and appends what the file
// has next; a line longer than the buffer doubles it.
bool TextCursor::refill() {
  if (eof_) return false;
  std::size_t keep = static_cast<std::size_t>(data_end_ - next_);
  if (keep == capacity_) {
    auto bigger = std::make_unique_for_overwrite<char[]>(2 * capacity_);
    std::memcpy(bigger.get(), next_, keep);
    buf_ = std::move(bigger);
    capacity_ *= 2;
  } else {
    std::memmove(buf_.get(), next_, keep);
  }
  std::size_t got = file_.read_up_to(buf_.get() + keep, capacity_ - keep);
  eof_ = keep + got < capacity_;
  next_ = buf_.get();
  data_end_ = buf_.get() + keep + got;
  return got > 0;
}

std::size_t TextCursor::estimate_lines() {
  if (next_ == data_end_) refill();
  std::size_t bytes = static_cast<std::size_t>(data_end_ - next_);
  std::size_t lines = 1;
  for (const char* p = next_; (p = static_cast<const char*>(
                                   std::memchr(p, '\n', static_cast<std::size_t>(data_end_ - p))));
       ++p) {
    ++lines;
  }
  if (eof_ || bytes == 0) return lines;
  double per_byte = static_cast<double>(lines) / static_cast<double>(bytes);
  return static_cast<std::size_t>(1.05 * per_byte * static_cast<double>(file_.size_hint())) + lines;
}

bool TextCursor::next_line() {
  for (;;) {
    std::size_t left = static_cast<std::size_t>(data_end_ - next_);
    auto* nl = static_cast<const char*>(std::memchr(next_, '\n', left));
    if (!nl && !eof_) {
      refill();
      continue;
    }
    if (left == 0) {
      p_ = line_end_ = next_;
      return false;
    }
    p_ = next_;
    line_end_ = nl ? nl : data_end_;
    next_ = nl ? nl + 1 : data_end_;
    ++line_;
    skip_blanks();
    if (p_ != line_end_ && *p_ != '#') return true;
  }
}

void TextCursor::skip_blanks() {
  while (p_ != line_end_ && is_blank(*p_)) ++p_;
}

bool TextCursor::at_line_end() {
  skip_blanks();
  return p_ == line_end_ || *p_ == '#';
}

const char* TextCursor::token_end(const char* from) const {
  const char* q = from;
  while (q != line_end_ && !is_blank(*q) && *q != '#') ++q;
  return q;
}

void TextCursor::fail(ErrorCode code, const std::string& message) const {
  throw Error(code, path() + ":" + std::to_string(line_) + ": " + message);
}

void TextCursor::fail_token(const char* what, const char* kind) const {
  std::size_t n = static_cast<std::size_t>(token_end(p_) - p_);
  fail(ErrorCode::kFormat, std::string(kind) + " " + what + " " + quote_bytes(p_, n));
}

double TextCursor::read_coordinate(const char* what) {
  if (at_line_end()) fail(ErrorCode::kFormat, std::string("missing ") + what);
  const char* start = p_;
  if (*start == '+' && start + 1 != line_end_ && start[1] != '-')
    ++start;  // from_chars rejects '+'
  double v = 0;
  auto [ptr, ec] = std::from_chars(start, line_end_, v);
  if (ec == std::errc::invalid_argument) fail_token(what, "bad");
  if (ptr != line_end_ && !is_blank(*ptr) && *ptr != '#') fail_token(what, "bad");
  std::string_view token(p_, static_cast<std::size_t>(ptr - p_));
  if (ec == std::errc::result_out_of_range) {
    // from_chars also calls a denormal underflow out of range; strtod tells the cases apart.
    v = std::strtod(std::string(token).c_str(), nullptr);
    if (!std::isfinite(v)) {
      fail(ErrorCode::kInvalidInput,
           std::string(what) + " " + std::string(token) + " is beyond the double range");
    }
  }
  if (!std::isfinite(v)) {
    fail(ErrorCode::kInvalidInput,
         std::string(what) + " is " + std::string(token) + " (NaN and Inf are not points)");
  }
  p_ = ptr;
  return v;
}

std::int64_t TextCursor::read_int(const char* what) {
  if (at_line_end()) fail(ErrorCode::kFormat, std::string("missing ") + what);
  const char* start = p_;
  if (*start == '+' && start + 1 != line_end_ && start[1] != '-') ++start;
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(start, line_end_, v);
  if (ec != std::errc{} || (ptr != line_end_ && !is_blank(*ptr) && *ptr != '#')) {
    fail_token(what, "bad");
  }
  p_ = ptr;
  return v;
}

}  // namespace dt3::io
