// The deterministic half-pair loop shared by the CSPH and momentum sums: each listed pair (i, j),
// i < j, is visited once, from i, and adds to both ends without atomics.
//
// Receivers (soil particles, [0, receivers)) are cut into blocks of at least the largest index
// distance of a receiver pair (pair_index_span), so a pair reaches at most the next block. What i
// adds to j goes to `same[j]` when j is in i's block and to `next[j]` otherwise; each has one
// writer (the block itself) adding in ascending i, and particle i's own sum is added to same[i]
// when the loop reaches it (every i' < i of the block is done by then). After the loop (one
// barrier) the total is same[i] + next[i]. What a block writes (and zeroes) is disjoint from what
// any other block writes, so the order of every sum is fixed by the particle order alone, whichever
// thread runs a block and when: the result is the same, bitwise, for any thread count. Each thread
// takes one contiguous run of blocks holding about its share of the pair entries (a slope's lower
// rows have more pairs per particle than its free surface); a dynamic schedule measured ~15 %
// slower on the seed case, as neighbouring blocks then sit in the other core's cache.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "solver/load_balance.h"
#include "solver/neighbour_search.h"

namespace slopesph {

// Eight doubles as one value of GCC's vector extension: the pair loops add a pair's eight terms to
// a sum with one vector operation (one AVX-512 register with -march=native, four SSE2 registers in
// a portable build). Lane operations are IEEE operations per lane; the order of a term's products
// is the code's, so it can differ in the last bit from a scalar loop that multiplies in another
// order.
using Lanes = double __attribute__((vector_size(64)));
using LaneIndex = std::int64_t __attribute__((vector_size(64)));

// Four doubles (one AVX2 register): the momentum loop's four sums.
using Lanes4 = double __attribute__((vector_size(32)));

// One receiver's running sums: up to eight numbers, one cache line (PairSum), or four
// (MomentumSum, half a line: the momentum loop has four sums, and a smaller sum halves what its
// partner updates and its zeroing move).
template <typename Vector>
struct alignas(sizeof(Vector)) LaneSum {
  Vector v{};
};
using PairSum = LaneSum<Lanes>;
using MomentumSum = LaneSum<Lanes4>;

// `same` sums at [0, receivers) and `next` sums at [receivers, 2 receivers) of one array, so that
// a pair finds its partner's sum by one offset instead of choosing between two arrays.
template <typename Sum>
struct HalfPairSums {
  std::vector<Sum> line;
  std::size_t receivers = 0;

  void resize(std::size_t count) {
    receivers = count;
    line.resize(2 * count);
  }
  Sum* same() { return line.data(); }
  Sum* next() { return line.data() + receivers; }
  // By reference, not by value: the solver is built with -march=native and its tests are not,
  // and an inline function that returned a vector by value would have two ABIs for one symbol.
  void total(std::size_t i, Sum& sum) const { sum.v = line[i].v + line[receivers + i].v; }
};

// The blocks [first, end) of the calling thread: contiguous, holding about its part of the
// receivers' entries (which are contiguous and ordered by query in the list) as LoadBalance
// splits them. The last thread also takes any trailing blocks without entries.
inline std::pair<long, long> my_blocks(const NeighbourList& list, std::size_t receivers,
                                       std::size_t block, const LoadBalance& balance) {
  const long blocks = static_cast<long>((receivers + block - 1) / block);
  const std::size_t entries = list.offsets[receivers] - list.offsets[0];
  const auto [first_entry, end_entry] = balance.my_range(entries);
  auto block_at = [&](std::size_t entry) {  // the first block starting at or after `entry`
    long lo = 0, hi = blocks;
    while (lo < hi) {
      const long mid = (lo + hi) / 2;
      if (list.offsets[static_cast<std::size_t>(mid) * block] - list.offsets[0] < entry)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  };
  const bool first = omp_get_thread_num() == 0;
  const bool last = omp_get_thread_num() + 1 == omp_get_num_threads();
  return {first ? 0 : block_at(first_entry), last ? blocks : block_at(end_entry)};
}

// Where the half-pair loop adds a pair's terms for its partner j: same[j] inside the receiver's
// block, next[j] = same[j + receivers] beyond it, nowhere for j that is not a receiver.
template <typename Sum>
struct PartnerSums {
  Sum* same;
  std::size_t receivers, block_end;

  Sum* of(std::uint32_t j) const {
    return j < receivers ? same + j + (j < block_end ? 0 : receivers) : nullptr;
  }
};

// Runs, for every receiver i, `receiver(i, begin, end, partners, own)`, which adds the terms of
// i's entries k in [begin, end) (the pairs (i, j = indices[k]), j > i) to `own`, i's running sum,
// and to partners.of(j). Each receiver writes its own loop over its entries, so the compiler
// keeps what it needs of i in registers (it could not across a callable per entry that reads i's
// data through pointers a partner write might alias). Call inside a parallel region (every
// thread); `sums` must be sized to `receivers` and `balance` adapted to the team outside the
// region. Ends with a barrier.
template <typename Sum, typename Receiver>
void for_each_receiver_half_pairs(const NeighbourList& list, std::size_t receivers,
                                  std::size_t block, HalfPairSums<Sum>& sums, LoadBalance& balance,
                                  Receiver&& receiver) {
  const double start = omp_get_wtime();
  const auto [first_block, end_block] = my_blocks(list, receivers, block, balance);
  for (long b = first_block; b < end_block; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(first + block, receivers);
    // Zero what this block accumulates into: its own `same`, the `next` of the following block,
    // and `next` of block 0 (no block feeds it).
    Sum* same = sums.same();
    std::fill(same + first, same + end, Sum{});
    std::fill(sums.next() + (first == 0 ? 0 : end), sums.next() + std::min(end + block, receivers),
              Sum{});
    const PartnerSums<Sum> partners{same, receivers, end};
    for (std::size_t i = first; i < end; ++i) {
      Sum own;
      receiver(i, list.upper[i], list.offsets[i + 1], partners, own);
      same[i].v = own.v + same[i].v;
    }
  }
  balance.record(omp_get_wtime() - start);
#pragma omp barrier
}

// for_each_receiver_half_pairs with `pair(i, k, j, own, partner)` for every entry.
template <typename Sum, typename Pair>
void for_each_half_pair(const NeighbourList& list, std::size_t receivers, std::size_t block,
                        HalfPairSums<Sum>& sums, LoadBalance& balance, Pair&& pair) {
  for_each_receiver_half_pairs(list, receivers, block, sums, balance,
                               [&](std::size_t i, std::uint32_t begin, std::uint32_t end,
                                   const PartnerSums<Sum>& partners, Sum& own) {
                                 for (std::uint32_t k = begin; k < end; ++k) {
                                   const std::uint32_t j = list.indices[k];
                                   pair(i, k, j, own, partners.of(j));
                                 }
                               });
}

}  // namespace slopesph
