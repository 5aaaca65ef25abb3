// packed_ids.hpp - a list of ids below a bound, each in the fewest bits that hold the bound.
//
// Holds the map from dt3's vertex order back to input indices (DelaunayState::orig), which
// only the output reads: it stays allocated through the whole run, at its peak. At 1M points
// 20 bits per id instead of 32 are 1.5 MB of that peak; at 10M, 24 bits are 10 MB.
//
// Ids are written in order (push_back) by one thread; reading is safe from any number.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "parallel/memory.hpp"

namespace dt3 {

class PackedIds {
 public:
  // Empty, with room for n ids, each below `bound` (bound >= 1).
  void reset(std::size_t n, std::uint64_t bound) {
    bits_ = 1;
    while (bits_ < 32 && (std::uint64_t{1} << bits_) < bound) ++bits_;
    mask_ = (std::uint64_t{1} << bits_) - 1;
    size_ = 0;
    words_.clear();
    // One word past the last id's: a read always looks at two (see operator[]).
    const std::size_t words = (n * static_cast<std::size_t>(bits_) + 63) / 64 + 1;
    reserve_huge(words_, words);
    words_.resize(words, 0);
  }

  // Appends id (below the bound, and within the room reset() made).
  void push_back(std::uint32_t id) {
    const std::size_t bit = size_++ * static_cast<std::size_t>(bits_);
    const std::size_t w = bit >> 6;
    const unsigned off = bit & 63;
    words_[w] |= std::uint64_t{id} << off;
    if (off + static_cast<unsigned>(bits_) > 64) words_[w + 1] |= std::uint64_t{id} >> (64 - off);
  }

  // The i-th id: the low word shifted down, the high word's bits above (shifted in two steps,
  // so that off = 0 shifts by 64 in all without a shift by 64, which C++ leaves undefined).
  std::uint32_t operator[](std::size_t i) const {
    const std::size_t bit = i * static_cast<std::size_t>(bits_);
    const std::size_t w = bit >> 6;
    const unsigned off = bit & 63;
    const std::uint64_t v = (words_[w] >> off) | ((words_[w + 1] << 1) << (63 - off));
    return static_cast<std::uint32_t>(v & mask_);
  }

  std::uint32_t back() const { return (*this)[size_ - 1]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int bits() const { return bits_; }
  void swap(PackedIds& o) noexcept {
    words_.swap(o.words_);
    std::swap(size_, o.size_);
    std::swap(bits_, o.bits_);
    std::swap(mask_, o.mask_);
  }

 private:
  BigVector<std::uint64_t> words_;
  std::size_t size_ = 0;
  int bits_ = 1;
  std::uint64_t mask_ = 1;
};

}  // namespace dt3
