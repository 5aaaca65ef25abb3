// radix_sort.hpp - stable parallel LSD radix sort of (64-bit key, 32-bit payload) pairs.
//
// Deterministic for any thread count: each pass splits the input into fixed chunks, counts
// digits per chunk, and scatters chunk by chunk in order, so equal keys keep their input order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "parallel/memory.hpp"
#include "parallel/parallel.hpp"

namespace dt3 {

struct KeyedIndex {
  std::uint64_t key;
  std::uint32_t index;
};

// Written whole before the sort (FillVector: no zeroing first).
using KeyedList = FillVector<KeyedIndex>;

// Sorts by key, stably; only the low `key_bits` bits of the keys are looked at.
void radix_sort(const Runtime& rt, KeyedList& items, int key_bits = 64);

}  // namespace dt3
