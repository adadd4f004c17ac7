/// \file NearTrace.cpp
/// The near pass of crisp rays: the lanes' DDA while a ray stays in the near-field cube, where
/// most steps of a sweep happen, with each key packed into one 64-bit lane and mirrored
/// (NearLanes): a step is one add, the end test one compare, the cube test one AND and the bit
/// number one XOR. A ray that steps out of the cube is handed on (LaneFeeder::handOn) to the
/// general loop, traceInLanesAvx2, which marks the far cells. Four lanes in AVX2 registers, or
/// eight in AVX-512 registers with the axis choice in mask registers.

#include <algorithm>

#include "LaneFeeder.h"

#if PVGRID_LANES

namespace pvgrid::detail {

/// The near pass: the lanes' loop for crisp rays while they stay in the near-field cube, with
/// the keys packed and mirrored (NearLanes), so a step is one add, the end test one compare,
/// the cube test one AND and the bit number one XOR. A ray that steps out of the cube is handed
/// on (LaneFeeder::handOn) to traceInLanesAvx2, which marks the far cells.
__attribute__((target("avx2,bmi2"))) void traceNearInLanesAvx2(LaneFeeder& feeder) {
  alignas(64) NearLanes<kLanes> lanes = {};
  feeder.queueNearRays(kLanes);
  for (int l = 0; l < kLanes; ++l)
    feeder.takeNearRay(lanes, l);
  // Cells visited, summed per lane over all its rays (less the hand-ons that found the end).
  __m256i visited = _mm256_setzero_si256();
  std::size_t not_visited = 0;

  std::uint64_t* const words = feeder.words();
  const __m256i one = _mm256_set1_epi64x(1);
  const __m256d step_x = _mm256_castsi256_pd(one);
  const __m256d step_y = _mm256_castsi256_pd(_mm256_set1_epi64x(std::int64_t(1) << kAxisBits));
  const __m256d step_z =
      _mm256_castsi256_pd(_mm256_set1_epi64x(std::int64_t(1) << (2 * kAxisBits)));
  const __m256i guards = _mm256_set1_epi64x(kFieldGuards);
  const __m256i zero = _mm256_setzero_si256();
  const __m256i scratch_bit = _mm256_set1_epi64x(std::int64_t(NearFieldMarks::kScratchWord) * 64);
  const __m256i low8 = _mm256_set1_epi64x(0xff);
  const __m256i mid8 = _mm256_set1_epi64x(0xff00);
  const __m256i high8 = _mm256_set1_epi64x(0xff0000);
  // The bit numbers of the previous step, marked during the next one (runWideNearLanes).
  alignas(32) std::int64_t bit_numbers[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(bit_numbers), scratch_bit);
  alignas(32) std::int64_t left[kLanes];

  for (;;) {
    __m256d tx = _mm256_load_pd(lanes.tx);
    __m256d ty = _mm256_load_pd(lanes.ty);
    __m256d tz = _mm256_load_pd(lanes.tz);
    const __m256d dx = _mm256_load_pd(lanes.dx);
    const __m256d dy = _mm256_load_pd(lanes.dy);
    const __m256d dz = _mm256_load_pd(lanes.dz);
    const __m256d length = _mm256_load_pd(lanes.length);
    __m256i key = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.key));
    const __m256i end = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.end));
    const __m256i mirror = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.mirror));
    const __m256i active = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.active));
    if (_mm256_movemask_pd(_mm256_castsi256_pd(active)) == 0)
      break;
    int ended = 0;
    __m256i visit;
    while (ended == 0) {
      // OctoMap's axis choice, as in traceInLanesAvx2; the sums are formed before the choice
      // is known, so the choice's latency is not followed by the add's.
      const __m256d x_before_y = _mm256_cmp_pd(tx, ty, _CMP_LT_OQ);
      const __m256d x_before_z = _mm256_cmp_pd(tx, tz, _CMP_LT_OQ);
      const __m256d y_before_z = _mm256_cmp_pd(ty, tz, _CMP_LT_OQ);
      const __m256d mx = _mm256_and_pd(x_before_y, x_before_z);
      const __m256d my = _mm256_andnot_pd(x_before_y, y_before_z);
      const __m256d mxy = _mm256_or_pd(mx, my);
      tx = _mm256_blendv_pd(tx, _mm256_add_pd(tx, dx), mx);
      ty = _mm256_blendv_pd(ty, _mm256_add_pd(ty, dy), my);
      tz = _mm256_blendv_pd(_mm256_add_pd(tz, dz), tz, mxy);
      key = _mm256_add_epi64(key, _mm256_castpd_si256(_mm256_blendv_pd(
                                      _mm256_blendv_pd(step_z, step_y, my), step_x, mx)));

      const __m256i done =
          _mm256_or_si256(_mm256_castpd_si256(_mm256_cmp_pd(
                              _mm256_min_pd(_mm256_min_pd(tx, ty), tz), length, _CMP_GT_OQ)),
                          _mm256_cmpeq_epi64(key, end));
      visit = _mm256_andnot_si256(done, active);
      visited = _mm256_sub_epi64(visited, visit);
      const __m256i inside = _mm256_cmpeq_epi64(_mm256_and_si256(key, guards), zero);
      const __m256i mark = _mm256_and_si256(visit, inside);
      // The cell's coordinates, 9 bits apart, packed 8 bits apart (NearFieldMarks::bitOf).
      const __m256i coords = _mm256_xor_si256(key, mirror);
      const __m256i bit_number =
          _mm256_or_si256(_mm256_or_si256(_mm256_and_si256(coords, low8),
                                          _mm256_and_si256(_mm256_srli_epi64(coords, 1), mid8)),
                          _mm256_and_si256(_mm256_srli_epi64(coords, 2), high8));
      markBitNumbers<kLanes>(words, bit_numbers);
      _mm256_store_si256(reinterpret_cast<__m256i*>(bit_numbers),
                         _mm256_blendv_epi8(scratch_bit, bit_number, mark));
      // A lane ends its ray at its end, and leaves the cube when it visits a cell outside.
      ended = _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_andnot_si256(mark, active)));
    }
    _mm256_store_pd(lanes.tx, tx);
    _mm256_store_pd(lanes.ty, ty);
    _mm256_store_pd(lanes.tz, tz);
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes.key), key);
    _mm256_store_si256(reinterpret_cast<__m256i*>(left), visit);
    for (; ended != 0; ended &= ended - 1) {
      const int l = __builtin_ctz(static_cast<unsigned>(ended));
      if (left[l] != 0 && !feeder.handOn(lanes, l))
        ++not_visited;
      feeder.takeNearRay(lanes, l);
    }
  }
  markBitNumbers<kLanes>(words, bit_numbers);
  alignas(32) std::int64_t counts[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(counts), visited);
  feeder.addSteps(std::size_t(counts[0] + counts[1] + counts[2] + counts[3]) - not_visited);
}

// GCC 12's AVX-512 headers start masked intrinsics from _mm512_undefined_*, which
// -Wmaybe-uninitialized reports at every use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace {

#define PVGRID_WIDE_INLINE \
  __attribute__((always_inline, target("avx512f,avx512dq,avx512vbmi,bmi2"))) inline

/// The constants of a step of eight lanes.
struct WideStepConstants {
  __m512i one, step_y, step_z, pack_bytes, scratch_bit;
};

PVGRID_WIDE_INLINE void setWideStepConstants(WideStepConstants& c) {
  c.one = _mm512_set1_epi64(1);
  c.step_y = _mm512_set1_epi64(std::int64_t(1) << kAxisBits);
  c.step_z = _mm512_set1_epi64(std::int64_t(1) << (2 * kAxisBits));
  // The bit number of lanes that mark nothing: the scratch word's first bit.
  c.scratch_bit = _mm512_set1_epi64(std::int64_t(NearFieldMarks::kScratchWord) * 64);
  // The cell's coordinates, 9 bits apart, packed 8 bits apart (NearFieldMarks::bitOf) by one
  // byte shuffle: bytes 0-2 take the bits from 0, 9 and 18, the others zeros.
  c.pack_bytes = _mm512_set1_epi64(0x2020202020120900);
}

/// The DDA state of eight lanes as both eight-lane loops keep it in registers: t and its
/// increment per axis, the packed key and its mirror (NearLanes' form).
struct WideDda {
  __m512d tx, ty, tz, dx, dy, dz;
  __m512i key, mirror;

  /// Zeros, so lanes without a ray step on defined values.
  PVGRID_WIDE_INLINE void clear() {
    tx = ty = tz = dx = dy = dz = _mm512_setzero_pd();
    key = mirror = _mm512_setzero_si512();
  }

  /// The entries from `next` on of a queue with these fields (NearQueue, CountedNearQueue),
  /// expanded into the lanes of `fill`.
  template <class Queue>
  PVGRID_WIDE_INLINE void expand(const Queue& queue, __mmask8 fill, std::size_t next) {
    tx = _mm512_mask_expandloadu_pd(tx, fill, queue.tx.data() + next);
    ty = _mm512_mask_expandloadu_pd(ty, fill, queue.ty.data() + next);
    tz = _mm512_mask_expandloadu_pd(tz, fill, queue.tz.data() + next);
    dx = _mm512_mask_expandloadu_pd(dx, fill, queue.dx.data() + next);
    dy = _mm512_mask_expandloadu_pd(dy, fill, queue.dy.data() + next);
    dz = _mm512_mask_expandloadu_pd(dz, fill, queue.dz.data() + next);
    key = _mm512_mask_expandloadu_epi64(key, fill, queue.key.data() + next);
    mirror = _mm512_mask_expandloadu_epi64(mirror, fill, queue.mirror.data() + next);
  }

  /// One step of OctoMap's loop in every lane: the axis whose t is smallest (ties as OctoMap
  /// breaks them) takes its increment and its step; the other axes are left as they are.
  PVGRID_WIDE_INLINE void step(const WideStepConstants& c) {
    const __mmask8 x_before_y = _mm512_cmp_pd_mask(tx, ty, _CMP_LT_OQ);
    const __mmask8 x_before_z = _mm512_cmp_pd_mask(tx, tz, _CMP_LT_OQ);
    const __mmask8 y_before_z = _mm512_cmp_pd_mask(ty, tz, _CMP_LT_OQ);
    const __mmask8 mx = _kand_mask8(x_before_y, x_before_z);
    const __mmask8 my = _kandn_mask8(x_before_y, y_before_z);
    const __mmask8 mz = _knot_mask8(_kor_mask8(mx, my));
    tx = _mm512_mask_add_pd(tx, mx, tx, dx);
    ty = _mm512_mask_add_pd(ty, my, ty, dy);
    tz = _mm512_mask_add_pd(tz, mz, tz, dz);
    key = _mm512_add_epi64(
        key, _mm512_mask_blend_epi64(mx, _mm512_mask_blend_epi64(my, c.step_z, c.step_y), c.one));
  }

  /// Stores the bit numbers of the lanes' cells (key ^ mirror, packed) in `bits`, the scratch
  /// word's bit for the lanes not in `mark`.
  PVGRID_WIDE_INLINE void storeBitNumbers(__mmask8 mark, const WideStepConstants& c,
                                          std::int64_t* bits) const {
    const __m512i bit_number =
        _mm512_multishift_epi64_epi8(c.pack_bytes, _mm512_xor_si512(key, mirror));
    _mm512_store_si512(bits, _mm512_mask_blend_epi64(mark, c.scratch_bit, bit_number));
  }
};

/// The lanes of `ended` that take the next rays of a queue of `size` rays whose next one is
/// `next`: all of them, or as many as are left, in lane order.
PVGRID_WIDE_INLINE __mmask8 lanesToFill(__mmask8 ended, std::size_t size, std::size_t next) {
  const std::size_t wanted = std::size_t(__builtin_popcount(_cvtmask8_u32(ended)));
  const std::size_t left_in_queue = size - next;
  return wanted <= left_in_queue
             ? ended
             : _cvtu32_mask8(_pdep_u32((1u << left_in_queue) - 1u, _cvtmask8_u32(ended)));
}

/// The eight lanes of the AVX-512 near pass between two hand-ons: their rays, which of them
/// hold a ray, which ended (to be filled) and which visited their last cell.
struct WideNearState {
  /// Zeroed, so lanes without a ray step on defined values.
  NearLanes<kMaxLanes> lanes = {};
  __mmask8 active = 0;
  __mmask8 ended = 0xff;
  __mmask8 visit = 0;
  /// The next ray of the queue, and the cells visited so far.
  std::size_t next = 0;
  std::size_t visited = 0;
};

/// Runs the lanes of `state` (filling ended lanes from `queue`) until a ray steps out of the
/// cube or the queue and lanes are used up. The lanes stay in registers from ray to ray: ended
/// lanes are filled by one expanding load per field. Nothing here calls a function, so GCC
/// keeps the lanes in registers (with a call in the loop, it kept them in memory).
__attribute__((target("avx512f,avx512dq,avx512vbmi,bmi2"))) void runWideNearLanes(
    const NearQueue& queue, std::uint64_t* const words, WideNearState& state) {
  constexpr int kWide = kMaxLanes;
  WideStepConstants c;
  setWideStepConstants(c);
  const __m512i guards = _mm512_set1_epi64(kFieldGuards);
  // The bit numbers of the previous step, marked during the next one (and at the end), so that
  // a step's loads of them find values stored a step earlier.
  alignas(64) std::int64_t bit_numbers[kWide];
  _mm512_store_si512(bit_numbers, c.scratch_bit);

  NearLanes<kWide>& lanes = state.lanes;
  WideDda dda;
  dda.tx = _mm512_load_pd(lanes.tx);
  dda.ty = _mm512_load_pd(lanes.ty);
  dda.tz = _mm512_load_pd(lanes.tz);
  dda.dx = _mm512_load_pd(lanes.dx);
  dda.dy = _mm512_load_pd(lanes.dy);
  dda.dz = _mm512_load_pd(lanes.dz);
  dda.key = _mm512_load_si512(lanes.key);
  dda.mirror = _mm512_load_si512(lanes.mirror);
  __m512d length = _mm512_load_pd(lanes.length);
  __m512i end = _mm512_load_si512(lanes.end);
  __m512i ray = _mm512_load_si512(lanes.ray);
  __mmask8 active = state.active;
  __mmask8 ended = state.ended;
  __mmask8 visit = 0;
  std::size_t next = state.next;
  std::size_t visited = state.visited;
  for (;;) {
    // The ended lanes take the next rays of the queue, in lane order (as many as are left).
    const __mmask8 fill = lanesToFill(ended, queue.size, next);
    dda.expand(queue, fill, next);
    length = _mm512_mask_expandloadu_pd(length, fill, queue.length.data() + next);
    end = _mm512_mask_expandloadu_epi64(end, fill, queue.end.data() + next);
    ray = _mm512_mask_expandloadu_epi64(ray, fill, queue.ray.data() + next);
    next += std::size_t(__builtin_popcount(_cvtmask8_u32(fill)));
    active = _kor_mask8(_kandn_mask8(ended, active), fill);
    if (active == 0)
      break;

    ended = 0;
    while (ended == 0) {
      dda.step(c);
      const __mmask8 done =
          _kor_mask8(_mm512_cmp_pd_mask(_mm512_min_pd(_mm512_min_pd(dda.tx, dda.ty), dda.tz),
                                        length, _CMP_GT_OQ),
                     _mm512_cmpeq_epi64_mask(dda.key, end));
      visit = _kandn_mask8(done, active);
      visited += static_cast<std::size_t>(__builtin_popcount(_cvtmask8_u32(visit)));
      const __mmask8 mark = _kand_mask8(visit, _mm512_testn_epi64_mask(dda.key, guards));
      markBitNumbers<kWide>(words, bit_numbers);
      dda.storeBitNumbers(mark, c, bit_numbers);
      ended = _kandn_mask8(mark, active);
    }
    // A lane that stepped out of the cube visits the cell outside: it is handed on.
    if (_kand_mask8(ended, visit) != 0)
      break;
  }
  markBitNumbers<kWide>(words, bit_numbers);
  _mm512_store_pd(lanes.tx, dda.tx);
  _mm512_store_pd(lanes.ty, dda.ty);
  _mm512_store_pd(lanes.tz, dda.tz);
  _mm512_store_pd(lanes.dx, dda.dx);
  _mm512_store_pd(lanes.dy, dda.dy);
  _mm512_store_pd(lanes.dz, dda.dz);
  _mm512_store_pd(lanes.length, length);
  _mm512_store_si512(lanes.key, dda.key);
  _mm512_store_si512(lanes.end, end);
  _mm512_store_si512(lanes.mirror, dda.mirror);
  _mm512_store_si512(lanes.ray, ray);
  state.active = active;
  state.ended = ended;
  state.visit = visit;
  state.next = next;
  state.visited = visited;
}

/// Eight lanes of rays of known length (runCountedNearLanes): their DDA states, the cells each
/// lane's ray has left (`remaining`; `left` counts down within a run), which lanes hold a ray
/// and which have ended.
struct CountedGroup {
  WideDda dda;
  __m512i remaining, left;
  __mmask8 active = 0;
  __mmask8 ended = 0xff;

  /// Lanes without a ray: zeros, so they step on defined values (and mark the scratch word).
  PVGRID_WIDE_INLINE void clear() {
    dda.clear();
    remaining = left = _mm512_setzero_si512();
  }

  /// The ended lanes take the next rays of the queue from `next` (as many as are left).
  PVGRID_WIDE_INLINE void fill(const CountedNearQueue& queue, std::size_t& next) {
    const __mmask8 fill = lanesToFill(ended, queue.size, next);
    dda.expand(queue, fill, next);
    remaining = _mm512_mask_expandloadu_epi64(remaining, fill, queue.remaining.data() + next);
    next += std::size_t(__builtin_popcount(_cvtmask8_u32(fill)));
    active = _kor_mask8(_kandn_mask8(ended, active), fill);
    ended = 0;
  }

  /// Takes `run` cells off every lane's rest and marks the lanes whose rays are then done.
  PVGRID_WIDE_INLINE void advance(std::int64_t run) {
    left = remaining;
    remaining = _mm512_sub_epi64(remaining, _mm512_set1_epi64(run));
    ended = _kand_mask8(active, _mm512_cmple_epi64_mask(remaining, _mm512_setzero_si512()));
  }

  /// One step of every lane; the bit numbers of the new cells go to `bits` (the scratch bit for
  /// lanes whose rays have visited all their cells).
  PVGRID_WIDE_INLINE void step(const WideStepConstants& c, std::int64_t* bits) {
    dda.step(c);
    const __mmask8 mark =
        _kand_mask8(active, _mm512_cmpgt_epi64_mask(left, _mm512_setzero_si512()));
    left = _mm512_sub_epi64(left, c.one);
    dda.storeBitNumbers(mark, c, bits);
  }
};

/// The rays of known length (CountedNearQueue) in two groups of eight lanes, stepped together
/// so that their dependency chains (compare, mask, masked add) overlap. The length of each run
/// of the loop is known when it starts (until the first of the lanes' rays has visited its last
/// cell, and a slack beyond), so the steps need none of the end tests of runWideNearLanes (end
/// cell, length, leaving the cube: a ray's cells lie between its first and end cells, in the
/// cube). The steps themselves are runWideNearLanes'.
__attribute__((target("avx512f,avx512dq,avx512vbmi,bmi2"))) void runCountedNearLanes(
    const CountedNearQueue& queue, std::uint64_t* const words) {
  WideStepConstants c;
  setWideStepConstants(c);
  // The bit numbers of the previous step of both groups, marked during the next step.
  alignas(64) std::int64_t bit_numbers[2 * kMaxLanes];
  _mm512_store_si512(bit_numbers, c.scratch_bit);
  _mm512_store_si512(bit_numbers + kMaxLanes, c.scratch_bit);

  // A run goes on `slack` steps past the first ray's end, the lanes whose rays have ended
  // marking nothing, so that one refill serves several rays: leaving the loop costs about as
  // much as 45 idle lane steps. About a sixth of the queue's mean ray (12 steps for the sample
  // room at 5 cm, 3 at 20 cm) measured best.
  const std::int64_t slack = queue.size == 0
                                 ? 0
                                 : std::clamp(std::int64_t(queue.cells / queue.size) / 6,
                                              std::int64_t(1), std::int64_t(16));
  CountedGroup a;
  CountedGroup b;
  a.clear();
  b.clear();
  std::size_t next = 0;
  for (;;) {
    if (a.ended != 0)
      a.fill(queue, next);
    if (b.ended != 0)
      b.fill(queue, next);
    if (_kor_mask8(a.active, b.active) == 0)
      break;
    // Every queued ray has a cell left to visit, so a run has at least one step.
    const std::int64_t run = std::min(_mm512_mask_reduce_min_epi64(a.active, a.remaining),
                                      _mm512_mask_reduce_min_epi64(b.active, b.remaining)) +
                             slack;
    a.advance(run);
    b.advance(run);
    for (std::int64_t i = 0; i < run; ++i) {
      markBitNumbers<2 * kMaxLanes>(words, bit_numbers);
      a.step(c, bit_numbers);
      b.step(c, bit_numbers + kMaxLanes);
    }
  }
  markBitNumbers<2 * kMaxLanes>(words, bit_numbers);
}

}  // namespace

/// The near pass in the eight lanes of AVX-512 registers, as traceNearInLanesAvx2 with the
/// axis choice and the lane states in mask registers: the chosen axis' t and key are masked
/// adds, so an axis not stepped is left as it is, as in OctoMap's loop. The rays of known length
/// run first, without end tests (runCountedNearLanes); the others run in runWideNearLanes until
/// a ray steps out of the cube (rare in a room), which is handed on here. The queues are
/// LaneFeeder::startNearInLanesAvx512's.
void traceNearInLanesAvx512(LaneFeeder& feeder) {
  runCountedNearLanes(feeder.countedQueue(), feeder.words());
  alignas(64) WideNearState state;
  for (;;) {
    runWideNearLanes(feeder.nearQueue(), feeder.words(), state);
    if (state.active == 0)
      break;
    for (unsigned e = state.ended & state.visit; e != 0; e &= e - 1) {
      if (!feeder.handOn(state.lanes, __builtin_ctz(e)))
        --state.visited;
    }
  }
  feeder.addSteps(state.visited);
}
#pragma GCC diagnostic pop
#undef PVGRID_WIDE_INLINE

}  // namespace pvgrid::detail

#endif  // PVGRID_LANES
