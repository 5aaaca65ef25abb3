// npy.cpp - NumPy ".npy": magic, version, a Python-dict header, then the raw array.
//
// Only what a point array needs: dtype float64 or float32 in either byte order, C or Fortran
// order, shape (N, 3). Errors name the byte offset of the problem.
#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include "dt3/error.hpp"
#include "io/atomic_file.hpp"
#include "io/formats.hpp"
#include "io/input_file.hpp"
#include "parallel/memory.hpp"

namespace dt3::io {
namespace {

constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kMagicSize = 6;
constexpr std::size_t kMaxHeader = std::size_t{1} << 20;  // numpy writes well under 1 KB

struct NpyHeader {
  std::size_t item_size = 0;  // 4 or 8
  bool big_endian = false;
  bool fortran_order = false;
  std::size_t rows = 0;
  std::size_t data_offset = 0;
};

[[noreturn]] void fail_at(const std::string& path, std::size_t offset, const std::string& msg) {
  throw Error(ErrorCode::kFormat, path + ": byte " + std::to_string(offset) + ": " + msg);
}

// A parser for the one dict literal numpy writes: {'descr': ..., 'fortran_order': ...,
// 'shape': (...), } with the keys in any order.
class DictParser {
 public:
  // header holds the dict text, which starts at byte `origin` of the file.
  DictParser(const std::string& header, std::size_t origin, const std::string& path)
      : base_(header.data()), end_(header.size()), origin_(origin), path_(path) {}

  NpyHeader parse();

 private:
  void skip_spaces() {
    while (pos_ < end_ && (base_[pos_] == ' ' || base_[pos_] == '\n' || base_[pos_] == '\t'))
      ++pos_;
  }
  bool accept(char c) {
    skip_spaces();
    if (pos_ < end_ && base_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c, const char* where) {
    if (!accept(c)) fail(pos_, std::string("npy header: expected '") + c + "' " + where);
  }
  std::string_view string_literal();
  bool bool_literal();
  std::size_t int_literal();
  void shape_literal(NpyHeader& h);

  [[noreturn]] void fail(std::size_t pos, const std::string& msg) const {
    fail_at(path_, origin_ + pos, msg);
  }

  const char* base_;
  std::size_t pos_ = 0, end_, origin_;
  const std::string& path_;
};

std::string_view DictParser::string_literal() {
  skip_spaces();
  if (pos_ >= end_ || (base_[pos_] != '\'' && base_[pos_] != '"')) {
    fail(pos_, "npy header: expected a quoted string");
  }
  char quote = base_[pos_++];
  std::size_t start = pos_;
  while (pos_ < end_ && base_[pos_] != quote) ++pos_;
  if (pos_ >= end_) fail(start, "npy header: unterminated string");
  return {base_ + start, pos_++ - start};
}

bool DictParser::bool_literal() {
  skip_spaces();
  std::string_view rest(base_ + pos_, end_ - pos_);
  if (rest.starts_with("True")) {
    pos_ += 4;
    return true;
  }
  if (rest.starts_with("False")) {
    pos_ += 5;
    return false;
  }
  fail(pos_, "npy header: expected True or False");
}

std::size_t DictParser::int_literal() {
  skip_spaces();
  std::size_t v = 0;
  auto [ptr, ec] = std::from_chars(base_ + pos_, base_ + end_, v);
  if (ec != std::errc{}) fail(pos_, "npy header: expected a dimension");
  pos_ = static_cast<std::size_t>(ptr - base_);
  return v;
}

void DictParser::shape_literal(NpyHeader& h) {
  std::size_t at = pos_;
  expect('(', "to open the shape");
  std::size_t dims[3] = {0, 0, 0};
  int count = 0;
  while (!accept(')')) {
    if (count == 3) fail(at, "shape must be (N, 3)");
    dims[count++] = int_literal();
    if (!accept(',')) {
      expect(')', "to close the shape");
      break;
    }
  }
  if (count != 2 || dims[1] != 3) fail(at, "shape must be (N, 3)");
  h.rows = dims[0];
}

NpyHeader DictParser::parse() {
  NpyHeader h;
  bool seen_descr = false, seen_order = false, seen_shape = false;
  expect('{', "to open the header dict");
  while (!accept('}')) {
    std::size_t key_at = pos_;
    std::string_view key = string_literal();
    expect(':', "after a key");
    if (key == "descr") {
      std::size_t at = pos_;
      std::string_view d = string_literal();
      if (d == "<f8" || d == ">f8" || d == "<f4" || d == ">f4") {
        h.big_endian = d[0] == '>';
        h.item_size = d[2] == '8' ? 8 : 4;
      } else {
        fail(at, "unsupported dtype '" + std::string(d) + "' (need <f8, >f8, <f4 or >f4)");
      }
      seen_descr = true;
    } else if (key == "fortran_order") {
      h.fortran_order = bool_literal();
      seen_order = true;
    } else if (key == "shape") {
      shape_literal(h);
      seen_shape = true;
    } else {
      fail(key_at, "npy header: unexpected key '" + std::string(key) + "'");
    }
    if (!accept(',')) {
      expect('}', "to close the header dict");
      break;
    }
  }
  if (!seen_descr || !seen_order || !seen_shape) {
    fail(pos_, "npy header lacks descr, fortran_order or shape");
  }
  return h;
}

NpyHeader read_header(InputFile& file) {
  const std::string& path = file.path();
  unsigned char prefix[12];
  std::size_t got = file.read_up_to(prefix, 10);
  if (got == 0) throw Error(ErrorCode::kFormat, path + ": no points (empty file)");
  if (got < 8 || std::memcmp(prefix, kMagic, kMagicSize) != 0) {
    fail_at(path, 0, "not an npy file (no \\x93NUMPY magic)");
  }
  unsigned major = prefix[6];
  std::size_t len_size = major == 1 ? 2 : (major == 2 || major == 3) ? 4 : 0;
  if (len_size == 0) fail_at(path, 6, "unsupported npy version " + std::to_string(major));
  if (len_size == 4 && got == 10) got += file.read_up_to(prefix + 10, 2);
  std::size_t start = kMagicSize + 2 + len_size;
  if (got < start) fail_at(path, got, "truncated npy header");
  std::size_t header_len = 0;
  for (std::size_t i = 0; i < len_size; ++i) header_len |= std::size_t{prefix[8 + i]} << (8 * i);
  if (header_len > kMaxHeader)
    fail_at(path, 8, "implausible npy header length " + std::to_string(header_len));
  std::string header(header_len, '\0');
  got = file.read_up_to(header.data(), header_len);
  if (got < header_len) {
    fail_at(path, start + got,
            "truncated npy header (declares " + std::to_string(header_len) + " bytes)");
  }
  NpyHeader h = DictParser(header, start, path).parse();
  h.data_offset = start + header_len;
  return h;
}

double decode(const unsigned char* p, const NpyHeader& h) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < h.item_size; ++i) {
    std::size_t shift = 8 * (h.big_endian ? h.item_size - 1 - i : i);
    bits |= std::uint64_t{p[i]} << shift;
  }
  if (h.item_size == 8) return std::bit_cast<double>(bits);
  return static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
}

// Reads up to `bytes` bytes from `offset` on into dst. The first step takes what the file's
// size says is there; further steps (a pipe, or a file still growing) double, so a header
// claiming a huge shape never costs more memory than twice the bytes really present.
template <class T>
std::size_t read_growing(InputFile& file, std::vector<T>& dst, std::size_t bytes,
                         std::size_t offset) {
  constexpr std::size_t kMinStep = std::size_t{1} << 20;
  std::uint64_t size = file.size_hint();
  std::size_t step = size > offset ? static_cast<std::size_t>(size - offset) : kMinStep;
  std::size_t done = 0;
  while (done < bytes) {
    step = std::min(bytes - done, std::max(step, kMinStep));
    // (huge pages, and the 4 KiB ones faulted in by one call: a 24 MB file's first writes
    // to 4 KiB pages took 0.11 s on the machine measured)
    reserve_populated(dst, (done + step + sizeof(T) - 1) / sizeof(T));
    dst.resize((done + step + sizeof(T) - 1) / sizeof(T));
    std::size_t got = file.read_up_to(reinterpret_cast<char*>(dst.data()) + done, step);
    done += got;
    if (got < step) break;
    step = done;
  }
  return done;
}

void check_length(InputFile& file, const NpyHeader& h, std::size_t got) {
  std::size_t per_row = 3 * h.item_size;
  std::size_t want = h.rows * per_row;
  if (got < want) {
    fail_at(file.path(), h.data_offset + got,
            "truncated: shape (" + std::to_string(h.rows) + ", 3) needs " + std::to_string(h.rows) +
                " rows, the data holds " + std::to_string(got / per_row));
  }
  char extra;
  if (file.read_up_to(&extra, 1) != 0) {
    fail_at(
        file.path(), h.data_offset + want,
        "data continues past the shape (" + std::to_string(h.rows) + ", 3) the header declares");
  }
}

}  // namespace

std::vector<double> read_npy(const std::string& path) {
  InputFile file(path);
  NpyHeader h = read_header(file);
  if (h.rows > std::numeric_limits<std::size_t>::max() / 24) {
    fail_at(path, 0, "shape (" + std::to_string(h.rows) + ", 3) is beyond any file");
  }
  const std::size_t bytes = 3 * h.rows * h.item_size;
  std::vector<double> xyz;
  bool native = h.item_size == 8 && !h.fortran_order &&
                h.big_endian == (std::endian::native == std::endian::big);
  if (native) {
    check_length(file, h, read_growing(file, xyz, bytes, h.data_offset));
    xyz.resize(3 * h.rows);
  } else {
    std::vector<unsigned char> raw;
    check_length(file, h, read_growing(file, raw, bytes, h.data_offset));
    xyz.resize(3 * h.rows);
    for (std::size_t i = 0; i < h.rows; ++i) {
      for (std::size_t c = 0; c < 3; ++c) {
        std::size_t k = h.fortran_order ? c * h.rows + i : 3 * i + c;
        xyz[3 * i + c] = decode(raw.data() + k * h.item_size, h);
      }
    }
  }
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    if (!std::isfinite(xyz[i])) {
      throw Error(ErrorCode::kInvalidInput, path + ": point " + std::to_string(i / 3) +
                                                " (0-based): coordinate " + "xyz"[i % 3] +
                                                " is NaN or infinite");
    }
  }
  return xyz;
}

void write_npy(const std::string& path, const double* xyz, std::size_t n) {
  std::string header =
      "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(n) + ", 3), }";
  // numpy pads with spaces and a final '\n' so the data starts 64-byte aligned.
  std::size_t total = kMagicSize + 4 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header += '\n';
  AtomicFile out(path);
  out.put(std::string_view(kMagic, kMagicSize));
  out.put_char('\x01');
  out.put_char('\x00');
  out.put_char(static_cast<char>(header.size() & 0xff));
  out.put_char(static_cast<char>(header.size() >> 8));
  out.put(header);
  if constexpr (std::endian::native == std::endian::little) {
    out.put_raw(xyz, 3 * n * sizeof(double));
  } else {
    for (std::size_t i = 0; i < 3 * n; ++i) {
      auto bits = std::bit_cast<std::uint64_t>(xyz[i]);
      for (int b = 0; b < 8; ++b) out.put_char(static_cast<char>(bits >> (8 * b)));
    }
  }
  out.commit();
}

}  // namespace dt3::io
