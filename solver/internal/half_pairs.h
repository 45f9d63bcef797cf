// The deterministic half-pair loop shared by the CSPH and momentum sums: each listed pair (i, j),
// i < j, is visited once, from i, and adds to both ends without atomics.
//
// Receivers (soil particles, [0, receivers)) are cut into blocks of at least the largest index
// distance of a receiver pair (pair_index_span), so a pair reaches at most the next block. What i
// adds to j goes to `same[j]` when j is in i's block and to `next[j]` otherwise; each has one
// writer (the block itself) adding in an order the list fixes (ascending i; entry by entry within
// a regular group, see kGroup), and particle i's own sum is added to same[i] when the loop is
// past it (every i' < i of the block is done by then). After the loop (one
// barrier) the total is same[i] + next[i]. What a block writes (and zeroes) is disjoint from what
// any other block writes, so the order of every sum is fixed by the particle order alone, whichever
// thread runs a block and when: the result is the same, bitwise, for any thread count. Each thread
// takes one contiguous run of blocks holding about its share of the pair entries (a slope's lower
// rows have more pairs per particle than its free surface); a dynamic schedule measured ~15 %
// slower on the seed case, as neighbouring blocks then sit in the other core's cache.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>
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

// One receiver's running sums: up to eight numbers, one cache line.
struct alignas(64) PairSum {
  Lanes v{};
};

// `same` sums at [0, receivers) and `next` sums at [receivers, 2 receivers) of one array, so that
// a pair finds its partner's sum by one offset instead of choosing between two arrays.
struct HalfPairSums {
  std::vector<PairSum> line;
  std::size_t receivers = 0;

  void resize(std::size_t count) {
    receivers = count;
    line.resize(2 * count);
  }
  PairSum* same() { return line.data(); }
  PairSum* next() { return line.data() + receivers; }
  // By reference, not by value: the solver is built with -march=native and its tests are not,
  // and an inline function that returned a vector by value would have two ABIs for one symbol.
  void total(std::size_t i, PairSum& sum) const { sum.v = line[i].v + line[receivers + i].v; }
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
struct PartnerSums {
  PairSum* same;
  std::size_t receivers, block_end;

  PairSum* of(std::uint32_t j) const {
    return j < receivers ? same + j + (j < block_end ? 0 : receivers) : nullptr;
  }
};

// Receivers run in groups of kGroup where a group is regular: receivers i .. i + 7 each have
// `count` entries, and entry q of receiver i + l is the pair (i + l, j_q + l), the neighbourhood
// of i shifted by l particles, as along a lattice row; and each j_q .. j_q + 7 lies on one side of
// the block end and of the receivers' end. A group's pairs are then one vector per entry q, with
// every partner quantity one contiguous load (momentum_pairs.cc). Which receivers form a group
// depends on the list and the block only, never on the threads.
constexpr std::size_t kGroup = 8;

// The entries per receiver of the regular group starting at i, or 0 when it is not regular.
inline std::uint32_t regular_group_count(const NeighbourList& list, std::size_t i,
                                         std::size_t block_end, std::size_t receivers) {
  if (i + kGroup > block_end) return 0;
  const std::uint32_t first = list.upper[i];
  const std::uint32_t count = list.offsets[i + 1] - first;
  if (count == 0) return 0;
  const std::uint32_t* indices = list.indices.data();
  for (std::size_t l = 1; l < kGroup; ++l) {
    const std::uint32_t begin = first + static_cast<std::uint32_t>(l) * count;
    if (list.upper[i + l] != begin || list.offsets[i + l + 1] != begin + count) return 0;
    for (std::uint32_t q = 0; q < count; ++q)
      if (indices[begin + q] != indices[first + q] + l) return 0;
  }
  for (std::uint32_t q = 0; q < count; ++q) {
    const std::size_t low = indices[first + q], high = low + kGroup - 1;
    const bool one_side =
        (high < block_end || low >= block_end) && (high < receivers || low >= receivers);
    if (!one_side) return 0;
  }
  return count;
}

// The entry count of the group that starts at each receiver as the half-pair loop scans the
// blocks of `block` receivers (0 where none starts), computed once per neighbour list
// (NeighbourList::groups): finding the groups on the fly cost ~12 % of the momentum loop.
inline std::vector<std::uint16_t> group_schedule(const NeighbourList& list, std::size_t receivers,
                                                 std::size_t block) {
  std::vector<std::uint16_t> schedule(receivers, 0);
  for (std::size_t first = 0; first < receivers; first += block) {
    const std::size_t end = std::min(first + block, receivers);
    for (std::size_t i = first; i < end;) {
      const std::uint32_t count = regular_group_count(list, i, end, receivers);
      const bool grouped = count > 0 && count <= UINT16_MAX;
      schedule[i] = grouped ? static_cast<std::uint16_t>(count) : 0;
      i += grouped ? kGroup : 1;
    }
  }
  return schedule;
}

// No groups: every receiver runs on its own.
struct NoGroups {};

// Runs, for every receiver i, `receiver(i, begin, end, partners, own)`, which adds the terms of
// i's entries k in [begin, end) (the pairs (i, j = indices[k]), j > i) to `own`, i's running sum,
// and to partners.of(j). Each receiver writes its own loop over its entries, so the compiler
// keeps what it needs of i in registers (it could not across a callable per entry that reads i's
// data through pointers a partner write might alias). With a `group` callable, each regular group
// of receivers in the list's schedule (NeighbourList::groups, for these receivers and this
// block; without one every receiver runs on its own) runs as `group(i, count, partners, own)`,
// own[l] being receiver i + l's sum. Call inside a parallel region (every thread); `sums` must be
// sized to `receivers` and `balance` adapted to the team outside the region. Ends with a barrier.
template <typename Receiver, typename Group = NoGroups>
void for_each_receiver_half_pairs(const NeighbourList& list, std::size_t receivers,
                                  std::size_t block, HalfPairSums& sums, LoadBalance& balance,
                                  Receiver&& receiver, Group&& group = {}) {
  constexpr bool kGroups = !std::is_same_v<std::decay_t<Group>, NoGroups>;
  const bool scheduled =
      list.groups.size() == receivers && list.span_receivers == receivers && list.span == block;
  const double start = omp_get_wtime();
  const auto [first_block, end_block] = my_blocks(list, receivers, block, balance);
  for (long b = first_block; b < end_block; ++b) {
    const std::size_t first = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(first + block, receivers);
    // Zero what this block accumulates into: its own `same`, the `next` of the following block,
    // and `next` of block 0 (no block feeds it).
    PairSum* same = sums.same();
    std::fill(same + first, same + end, PairSum{});
    std::fill(sums.next() + (first == 0 ? 0 : end), sums.next() + std::min(end + block, receivers),
              PairSum{});
    const PartnerSums partners{same, receivers, end};
    for (std::size_t i = first; i < end;) {
      if constexpr (kGroups) {
        if (const std::uint32_t count = scheduled ? list.groups[i] : 0) {
          PairSum own[kGroup];
          group(i, count, partners, own);
          for (std::size_t l = 0; l < kGroup; ++l) same[i + l].v = own[l].v + same[i + l].v;
          i += kGroup;
          continue;
        }
      }
      PairSum own;
      receiver(i, list.upper[i], list.offsets[i + 1], partners, own);
      same[i].v = own.v + same[i].v;
      ++i;
    }
  }
  balance.record(omp_get_wtime() - start);
#pragma omp barrier
}

// for_each_receiver_half_pairs with `pair(i, k, j, own, partner)` for every entry.
template <typename Pair>
void for_each_half_pair(const NeighbourList& list, std::size_t receivers, std::size_t block,
                        HalfPairSums& sums, LoadBalance& balance, Pair&& pair) {
  for_each_receiver_half_pairs(list, receivers, block, sums, balance,
                               [&](std::size_t i, std::uint32_t begin, std::uint32_t end,
                                   const PartnerSums& partners, PairSum& own) {
                                 for (std::uint32_t k = begin; k < end; ++k) {
                                   const std::uint32_t j = list.indices[k];
                                   pair(i, k, j, own, partners.of(j));
                                 }
                               });
}

}  // namespace slopesph
