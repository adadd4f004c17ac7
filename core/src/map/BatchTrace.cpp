/// \file BatchTrace.cpp
/// traceAndMarkAll: the DDA of many rays, several at a time in the lanes of vector registers
/// where the CPU has AVX2. A ray's DDA is bound by its unpredictable choice of the axis to step;
/// with one ray per lane the choice becomes a mask and the rays advance together, branch-free.
/// Each lane does the scalar loop's arithmetic (the same double additions and comparisons, no
/// fused multiply-add), so the cells are OctoMap's, bit for bit. The lanes differ from the
/// scalar loop only where that cannot change a result: the axes not stepped add +0.0 (or are
/// left by a masked add), _mm256_min_pd differs from std::min only for NaN (t is never NaN),
/// and crisp rays compare t_entry with +infinity. A lane whose ray ends takes the next ray of
/// the chunk. Crisp rays run first in the near pass (NearTrace.cpp) while they stay in the
/// near-field cube (with AVX-512, started eight at a time straight into its queue:
/// NearStart.cpp); the rays it hands on, and rays with a stop distance, run in the general
/// loop here, which marks cells in the cube in its bitmap and keeps the others per lane, to mark
/// them in the hashed blocks when the lane's buffer cannot hold the next ray's cells or the
/// chunk ends. In the environment, PVGRID_SCALAR_DDA=1 selects the scalar loop and
/// PVGRID_DDA_AVX2=1 the four-lane near pass on CPUs with AVX-512 (tests).

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "LaneFeeder.h"
#include "RayMarks.h"

namespace pvgrid::detail {
namespace {

void traceOneByOne(const std::vector<TraceJob>& jobs, double resolution, double inv_resolution,
                   NearFieldMarks& near, std::vector<VoxelKey>& buffer, SweepMarks& marks,
                   std::size_t& steps, std::size_t& skipped) {
  // (traceAndMark grows the buffer as a ray needs.)
  for (const TraceJob& job : jobs) {
    const long visited = traceAndMark(job.origin, job.end, resolution, inv_resolution, job.stop,
                                      buffer, near, marks);
    if (visited < 0)
      ++skipped;
    else
      steps += static_cast<std::size_t>(visited);
  }
}

}  // namespace

#if PVGRID_LANES

// The loop is written with intrinsics in one function: GCC does not carry a function's target
// attribute into lambdas or helpers, and compiling the whole file with -mavx2 would let AVX2
// copies of inline library functions replace the portable ones at link time. (An AVX-512VL
// version, with mask registers and 32 vector registers, measured no faster on this machine.)

/// The lanes' loop: masks are vectors of all-ones or all-zeros lanes.
__attribute__((target("avx2,bmi2"))) void traceInLanesAvx2(LaneFeeder& feeder) {
  alignas(32) Lanes lanes = {};
  for (int l = 0; l < kLanes; ++l)
    feeder.refill(lanes, l);
  // Cells visited, summed per lane over all its rays.
  __m256i visited = _mm256_setzero_si256();

  std::uint64_t* const words = feeder.words();
  const __m256i ones = _mm256_set1_epi64x(-1);
  const __m256i one = _mm256_set1_epi64x(1);
  const __m256i zero = _mm256_setzero_si256();
  const __m256i outside = _mm256_set1_epi64x(~std::int64_t(NearFieldMarks::kCells - 1));
  // The bit number of lanes that mark nothing: the scratch word's first bit.
  const __m256i scratch_bit = _mm256_set1_epi64x(std::int64_t(NearFieldMarks::kScratchWord) * 64);
  // The bit numbers of the previous step, marked during the next one, so that a step's loads
  // of them find values stored a step earlier (3-4 % of the near pass in AVX-512 lanes).
  alignas(32) std::int64_t bit_numbers[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(bit_numbers), scratch_bit);

  for (;;) {
    // (Re)load the lanes; they stay in registers until a ray ends.
    __m256d tx = _mm256_load_pd(lanes.tx);
    __m256d ty = _mm256_load_pd(lanes.ty);
    __m256d tz = _mm256_load_pd(lanes.tz);
    const __m256d dx = _mm256_load_pd(lanes.dx);
    const __m256d dy = _mm256_load_pd(lanes.dy);
    const __m256d dz = _mm256_load_pd(lanes.dz);
    const __m256d length = _mm256_load_pd(lanes.length);
    const __m256d stop = _mm256_load_pd(lanes.stop);
    __m256i kx = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.kx));
    __m256i ky = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.ky));
    __m256i kz = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.kz));
    const __m256i sx = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.sx));
    const __m256i sy = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.sy));
    const __m256i sz = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.sz));
    const __m256i ex = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.ex));
    const __m256i ey = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.ey));
    const __m256i ez = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.ez));
    __m256i remaining = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.remaining));
    const __m256i active = _mm256_load_si256(reinterpret_cast<const __m256i*>(lanes.active));
    if (_mm256_movemask_pd(_mm256_castsi256_pd(active)) == 0)
      break;
    int ended = 0;
    while (ended == 0) {
      // OctoMap's axis choice: x if strictly before y and z, else y if strictly before z, else z.
      const __m256d x_before_y = _mm256_cmp_pd(tx, ty, _CMP_LT_OQ);
      const __m256d x_before_z = _mm256_cmp_pd(tx, tz, _CMP_LT_OQ);
      const __m256d y_before_z = _mm256_cmp_pd(ty, tz, _CMP_LT_OQ);
      const __m256d mx = _mm256_and_pd(x_before_y, x_before_z);
      const __m256d my = _mm256_andnot_pd(x_before_y, y_before_z);
      const __m256d mz = _mm256_andnot_pd(_mm256_or_pd(mx, my), _mm256_castsi256_pd(ones));
      const __m256d t_entry = _mm256_blendv_pd(_mm256_blendv_pd(tz, ty, my), tx, mx);
      tx = _mm256_add_pd(tx, _mm256_and_pd(dx, mx));
      ty = _mm256_add_pd(ty, _mm256_and_pd(dy, my));
      tz = _mm256_add_pd(tz, _mm256_and_pd(dz, mz));
      kx = _mm256_add_epi64(kx, _mm256_and_si256(sx, _mm256_castpd_si256(mx)));
      ky = _mm256_add_epi64(ky, _mm256_and_si256(sy, _mm256_castpd_si256(my)));
      kz = _mm256_add_epi64(kz, _mm256_and_si256(sz, _mm256_castpd_si256(mz)));
      remaining = _mm256_sub_epi64(remaining, one);

      // The scalar loop's stopping rules: the end cell, beyond the length, the stop distance;
      // a stopped lane visits nothing more.
      __m256i done = _mm256_castpd_si256(
          _mm256_or_pd(_mm256_cmp_pd(_mm256_min_pd(_mm256_min_pd(tx, ty), tz), length, _CMP_GT_OQ),
                       _mm256_cmp_pd(t_entry, stop, _CMP_GE_OQ)));
      const __m256i at_zero = _mm256_cmpeq_epi64(remaining, zero);
      if (_mm256_movemask_pd(_mm256_castsi256_pd(at_zero)) != 0) {
        const __m256i at_end = _mm256_and_si256(
            _mm256_and_si256(at_zero, _mm256_cmpeq_epi64(kx, ex)),
            _mm256_and_si256(_mm256_cmpeq_epi64(ky, ey), _mm256_cmpeq_epi64(kz, ez)));
        done = _mm256_or_si256(done, at_end);
      }
      const __m256i visit = _mm256_andnot_si256(done, active);
      visited = _mm256_sub_epi64(visited, visit);

      // Near-field marks: bit number x | y << 8 | z << 16 (NearFieldMarks::bitOf), split into
      // word and bit by scalar shifts (as in the near pass). Lanes that mark nothing OR into
      // the scratch word.
      const __m256i any = _mm256_or_si256(_mm256_or_si256(kx, ky), kz);
      const __m256i inside = _mm256_cmpeq_epi64(_mm256_and_si256(any, outside), zero);
      const __m256i mark = _mm256_and_si256(visit, inside);
      const __m256i bit_number =
          _mm256_or_si256(_mm256_or_si256(kx, _mm256_slli_epi64(ky, 8)), _mm256_slli_epi64(kz, 16));
      markBitNumbers<kLanes>(words, bit_numbers);
      _mm256_store_si256(reinterpret_cast<__m256i*>(bit_numbers),
                         _mm256_blendv_epi8(scratch_bit, bit_number, mark));

      const int far = _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_andnot_si256(inside, visit)));
      if (far != 0) {
        alignas(32) std::int64_t x[kLanes], y[kLanes], z[kLanes];
        _mm256_store_si256(reinterpret_cast<__m256i*>(x), kx);
        _mm256_store_si256(reinterpret_cast<__m256i*>(y), ky);
        _mm256_store_si256(reinterpret_cast<__m256i*>(z), kz);
        for (int l = 0; l < kLanes; ++l) {
          if (far & (1 << l))
            feeder.keepFar(l, x[l], y[l], z[l]);
        }
      }
      ended = _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_and_si256(done, active)));
    }
    // Only the state that changes while a ray is stepped is stored back.
    _mm256_store_pd(lanes.tx, tx);
    _mm256_store_pd(lanes.ty, ty);
    _mm256_store_pd(lanes.tz, tz);
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes.kx), kx);
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes.ky), ky);
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes.kz), kz);
    _mm256_store_si256(reinterpret_cast<__m256i*>(lanes.remaining), remaining);
    for (; ended != 0; ended &= ended - 1)
      feeder.refill(lanes, __builtin_ctz(static_cast<unsigned>(ended)));
  }
  markBitNumbers<kLanes>(words, bit_numbers);
  alignas(32) std::int64_t counts[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(counts), visited);
  feeder.addSteps(std::size_t(counts[0] + counts[1] + counts[2] + counts[3]));
  for (int l = 0; l < kLanes; ++l)
    feeder.flushFar(l);
}

#endif  // PVGRID_LANES

namespace {

#if PVGRID_LANES

/// True when the environment variable `name` is set to something other than "" or "0".
bool envSet(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' && std::string(value) != "0";
}

/// Whether traceAndMarkAll runs the lanes' loops (the CPU has AVX2 and BMI2, and
/// PVGRID_SCALAR_DDA is unset or 0), decided once.
bool batchTraceUsesLanes() {
  static const bool enabled = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2") &&
           !envSet("PVGRID_SCALAR_DDA");
  }();
  return enabled;
}

/// Whether the near pass runs in eight AVX-512 lanes (the CPU has AVX-512 F, DQ and VBMI, BMI2, and
/// PVGRID_DDA_AVX2 is unset or 0), decided once.
bool nearPassUsesAvx512() {
  static const bool enabled = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vbmi") && __builtin_cpu_supports("bmi2") &&
           !envSet("PVGRID_DDA_AVX2");
  }();
  return enabled;
}

#endif  // PVGRID_LANES

}  // namespace

void traceAndMarkAll(const std::vector<TraceJob>& jobs, double resolution, double inv_resolution,
                     NearFieldMarks& near, LaneBuffers& lanes, SweepMarks& marks,
                     std::size_t& steps, std::size_t& skipped) {
#if PVGRID_LANES
  if (batchTraceUsesLanes()) {
    LaneFeeder feeder(lanes, resolution, inv_resolution, near, marks, steps, skipped);
    if (nearPassUsesAvx512() && LaneFeeder::allCrisp(jobs)) {
      feeder.startNearInLanesAvx512(jobs);
      traceNearInLanesAvx512(feeder);
      feeder.beginFarPass();
    } else {
      feeder.start(jobs);
      if (feeder.allCrisp()) {
        traceNearInLanesAvx2(feeder);
        feeder.beginFarPass();
      }
    }
    traceInLanesAvx2(feeder);
    return;
  }
#endif
  traceOneByOne(jobs, resolution, inv_resolution, near, lanes.far[0], marks, steps, skipped);
}

}  // namespace pvgrid::detail
