/// \file NearStart.cpp
/// LaneFeeder::startNearInLanesAvx512: the DDA starts of a chunk's crisp rays, eight at a time
/// in AVX-512 lanes, written straight into the near pass's queue (NearQueue) in the order the
/// pass takes them. Each lane does startDda's float and double operations in the same order
/// (as startDdaInLanes does in four AVX2 lanes; nothing is fused), so every ray starts as it
/// would one at a time, bit for bit; only rays that start outside the near-field cube take the
/// scalar path to the far pass.

#include <cstddef>

#include "LaneFeeder.h"

#if PVGRID_LANES

namespace pvgrid::detail {

// GCC 12's AVX-512 headers start masked intrinsics from _mm512_undefined_*, which
// -Wmaybe-uninitialized reports at every use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace {

/// Appends the lanes `lanes` of the DDA fields both near queues hold (NearQueue,
/// CountedNearQueue) to `q`, in lane order, and returns where they start. The stores may write
/// up to seven entries past the new end (the queue has a lane group of room).
template <class Queue>
__attribute__((always_inline, target("avx512f,avx512dq"))) inline std::size_t appendDdaFields(
    Queue& q, __mmask8 lanes, const __m512d (&t_max)[3], const __m512d (&t_delta)[3],
    const __m512i& key, const __m512i& mirror) {
  const std::size_t at = q.size;
  _mm512_storeu_pd(q.tx.data() + at, _mm512_maskz_compress_pd(lanes, t_max[0]));
  _mm512_storeu_pd(q.ty.data() + at, _mm512_maskz_compress_pd(lanes, t_max[1]));
  _mm512_storeu_pd(q.tz.data() + at, _mm512_maskz_compress_pd(lanes, t_max[2]));
  _mm512_storeu_pd(q.dx.data() + at, _mm512_maskz_compress_pd(lanes, t_delta[0]));
  _mm512_storeu_pd(q.dy.data() + at, _mm512_maskz_compress_pd(lanes, t_delta[1]));
  _mm512_storeu_pd(q.dz.data() + at, _mm512_maskz_compress_pd(lanes, t_delta[2]));
  _mm512_storeu_si512(q.key.data() + at, _mm512_maskz_compress_epi64(lanes, key));
  _mm512_storeu_si512(q.mirror.data() + at, _mm512_maskz_compress_epi64(lanes, mirror));
  q.size = at + std::size_t(__builtin_popcount(_cvtmask8_u32(lanes)));
  return at;
}

}  // namespace

__attribute__((target("avx512f,avx512dq"))) void LaneFeeder::startNearInLanesAvx512(
    const std::vector<TraceJob>& jobs) {
  constexpr int kWide = kMaxLanes;
  rays_.clear();
  far_rays_.clear();
  all_crisp_ = true;
  jobs_ = &jobs;
  near_rays_.reset(jobs.size());
  counted_rays_.reset(jobs.size());
  near_next_ = 0;
  NearQueue& q = near_rays_;
  CountedNearQueue& cq = counted_rays_;

  const VoxelKey& base = cursor_.base_cell;
  const __m512d base_x = _mm512_set1_pd(base.x);
  const __m512d base_y = _mm512_set1_pd(base.y);
  const __m512d base_z = _mm512_set1_pd(base.z);
  const __m512d inv = _mm512_set1_pd(inv_resolution_);
  const __m512d res = _mm512_set1_pd(resolution_);
  const __m512d low = _mm512_set1_pd(-kMaxCellIndex);
  const __m512d high = _mm512_set1_pd(kMaxCellIndex);
  const __m512d half_cell = _mm512_set1_pd(static_cast<float>(resolution_ * 0.5));
  const __m512d half = _mm512_set1_pd(0.5);
  const __m512d zero = _mm512_setzero_pd();
  const __m512d none = _mm512_set1_pd(std::numeric_limits<double>::max());
  const __m512d sign = _mm512_set1_pd(-0.0);
  const __m512d last_cell = _mm512_set1_pd(double(kLastCell));
  const __m512i last_cell_i = _mm512_set1_epi64(kLastCell);
  const __m512d one = _mm512_set1_pd(1.0);
  // How far (in cells) an end point must lie from its cell's faces for its ray's number of steps
  // to be known: 1e-3 of a cell, plus the float rounding of the ray's direction and length over
  // its length (a few float ulps of it; 2e-6 is about 5 times that) and the float half cell of
  // the borders.
  const __m512d clear_cells = _mm512_set1_pd(1e-3 + 1e-7 * inv_resolution_);
  const __m512d clear_per_length = _mm512_set1_pd(2e-6 * inv_resolution_);
  const __m512i field = _mm512_set1_epi64((std::int64_t(1) << kAxisBits) - 1);
  std::uint64_t* const words = cursor_.words;

  // Lane p takes the jobs of part p of the chunk (as queueNearRays' parts), one per round, so
  // that consecutive queue entries come from different parts.
  const std::size_t n = jobs.size();
  std::size_t first[kWide];
  std::size_t count[kWide];
  for (int p = 0; p < kWide; ++p) {
    first[p] = n * std::size_t(p) / kWide;
    count[p] = n * std::size_t(p + 1) / kWide - first[p];
  }
  const std::size_t rounds = count[kWide - 1];  // the last part is the longest
  constexpr int kFloatsPerJob = sizeof(TraceJob) / sizeof(float);
  static_assert(sizeof(TraceJob) % sizeof(float) == 0 && offsetof(TraceJob, origin) == 0,
                "TraceJob is read as floats");
  const float* const job_floats = reinterpret_cast<const float*>(jobs.data());
  const int end_offset = int(offsetof(TraceJob, end) / sizeof(float));

  for (std::size_t i = 0; i < rounds; ++i) {
    alignas(64) std::int64_t job_index[kWide];
    unsigned lanes_used = 0;
    for (int p = 0; p < kWide; ++p) {
      job_index[p] = std::int64_t(first[p] + (i < count[p] ? i : 0));
      lanes_used |= unsigned(i < count[p]) << p;
    }
    const __mmask8 used = _cvtu32_mask8(lanes_used);
    const __m512i jobs_i = _mm512_load_si512(job_index);
    // Offsets in floats, 64-bit (any number of jobs).
    const __m512i float_index = _mm512_mullo_epi64(jobs_i, _mm512_set1_epi64(kFloatsPerJob));

    __m256 o[3], d[3];
    __m512d key[3], key_end[3], in_end_cell[3];
    __mmask8 in_grid = used;
    __mmask8 same_cell = used;
    for (int a = 0; a < 3; ++a) {
      o[a] = _mm512_i64gather_ps(float_index, job_floats + a, 4);
      const __m256 e = _mm512_i64gather_ps(float_index, job_floats + end_offset + a, 4);
      d[a] = _mm256_sub_ps(e, o[a]);
      // cellIndexChecked: floor(inv_resolution * coordinate) within +-kMaxCellIndex (NaN fails).
      key[a] = _mm512_roundscale_pd(_mm512_mul_pd(inv, _mm512_cvtps_pd(o[a])),
                                    _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
      const __m512d end_cells = _mm512_mul_pd(inv, _mm512_cvtps_pd(e));
      key_end[a] = _mm512_roundscale_pd(end_cells, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
      in_end_cell[a] = _mm512_sub_pd(end_cells, key_end[a]);  // exact: [0, 1)
      in_grid = _kand_mask8(in_grid, _mm512_cmp_pd_mask(key[a], low, _CMP_GE_OQ));
      in_grid = _kand_mask8(in_grid, _mm512_cmp_pd_mask(key[a], high, _CMP_LE_OQ));
      in_grid = _kand_mask8(in_grid, _mm512_cmp_pd_mask(key_end[a], low, _CMP_GE_OQ));
      in_grid = _kand_mask8(in_grid, _mm512_cmp_pd_mask(key_end[a], high, _CMP_LE_OQ));
      same_cell = _kand_mask8(same_cell, _mm512_cmp_pd_mask(key[a], key_end[a], _CMP_EQ_OQ));
    }
    counted_skipped_ += unsigned(__builtin_popcount(_cvtmask8_u32(_kandn_mask8(in_grid, used))));
    // octomapNorm in float, square-rooted in double, and the float direction.
    const __m256 sq =
        _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(d[0], d[0]), _mm256_mul_ps(d[1], d[1])),
                      _mm256_mul_ps(d[2], d[2]));
    const __m256 length = _mm512_cvtpd_ps(_mm512_sqrt_pd(_mm512_cvtps_pd(sq)));
    const __mmask8 started =
        _kand_mask8(_kandn_mask8(same_cell, in_grid),
                    _mm512_cmp_pd_mask(_mm512_cvtps_pd(length), zero, _CMP_GT_OQ));
    if (started == 0)
      continue;
    counted_steps_ += unsigned(__builtin_popcount(_cvtmask8_u32(started)));

    __m512d t_max[3], t_delta[3], rel[3], rel_end[3];
    __mmask8 down[3];
    __mmask8 inside = started;
    for (int a = 0; a < 3; ++a) {
      const __m512d dir = _mm512_cvtps_pd(_mm256_div_ps(d[a], length));
      const __mmask8 moving = _mm512_cmp_pd_mask(dir, zero, _CMP_NEQ_OQ);
      down[a] = _mm512_cmp_pd_mask(dir, zero, _CMP_LT_OQ);
      // The border of the origin's cell ahead: its centre plus half a cell (as a float) ahead.
      const __m512d ahead = _mm512_or_pd(half_cell, _mm512_and_pd(sign, dir));
      const __m512d border = _mm512_add_pd(_mm512_mul_pd(_mm512_add_pd(key[a], half), res), ahead);
      const __m512d tm = _mm512_div_pd(_mm512_sub_pd(border, _mm512_cvtps_pd(o[a])), dir);
      const __m512d td = _mm512_div_pd(res, _mm512_andnot_pd(sign, dir));
      t_max[a] = _mm512_mask_blend_pd(moving, none, tm);
      t_delta[a] = _mm512_mask_blend_pd(moving, none, td);
      const __m512d b = a == 0 ? base_x : (a == 1 ? base_y : base_z);
      rel[a] = _mm512_sub_pd(key[a], b);
      rel_end[a] = _mm512_sub_pd(key_end[a], b);
      inside = _kand_mask8(inside, _mm512_cmp_pd_mask(rel[a], zero, _CMP_GE_OQ));
      inside = _kand_mask8(inside, _mm512_cmp_pd_mask(rel[a], last_cell, _CMP_LE_OQ));
    }

    // Rays starting outside the cube: one by one to the far pass (rare).
    for (unsigned e = _cvtmask8_u32(_kandn_mask8(inside, started)); e != 0; e &= e - 1) {
      const TraceJob& job = jobs[std::size_t(job_index[__builtin_ctz(e)])];
      DdaStart s{};
      startDda(job.origin, job.end, resolution_, inv_resolution_, job.stop, s);
      markFarCells(&s.key, 1, marks_);
      far_rays_.push_back(laneRayOf(s, job.stop));
    }
    if (inside == 0)
      continue;

    // The near pass's form (queueNearRay): keys mirrored along the axes that step down and
    // packed 9 bits apart; the end only when it lies in the cube.
    __m512i packed_key = _mm512_setzero_si512();
    __m512i packed_end = _mm512_setzero_si512();
    __m512i packed_mirror = _mm512_setzero_si512();
    __m512i end_outside = _mm512_setzero_si512();
    alignas(64) std::int64_t bit_numbers[kWide];
    __m512i bit_number = _mm512_setzero_si512();
    for (int a = 0; a < 3; ++a) {
      const __m512i k = _mm512_cvtpd_epi64(rel[a]);
      const __m512i mirror = _mm512_maskz_mov_epi64(down[a], last_cell_i);
      // The end relative to the cube may be any cell index (exact in double), mirrored by
      // subtraction as in queueNearRay.
      const __m512d end_rel = _mm512_mask_sub_pd(rel_end[a], down[a], last_cell, rel_end[a]);
      const __mmask8 end_in = _kand_mask8(_mm512_cmp_pd_mask(end_rel, zero, _CMP_GE_OQ),
                                          _mm512_cmp_pd_mask(end_rel, last_cell, _CMP_LE_OQ));
      end_outside =
          _mm512_or_si512(end_outside, _mm512_maskz_mov_epi64(_knot_mask8(end_in), last_cell_i));
      const __m512i e = _mm512_maskz_cvtpd_epi64(end_in, end_rel);
      const int shift = a * kAxisBits;
      packed_key = _mm512_or_si512(packed_key,
                                   _mm512_slli_epi64(_mm512_xor_si512(k, mirror), unsigned(shift)));
      packed_end = _mm512_or_si512(packed_end, _mm512_slli_epi64(e, unsigned(shift)));
      packed_mirror = _mm512_or_si512(packed_mirror, _mm512_slli_epi64(mirror, unsigned(shift)));
      bit_number = _mm512_or_si512(bit_number, _mm512_slli_epi64(k, unsigned(8 * a)));
    }
    const __mmask8 end_in_cube = _mm512_testn_epi64_mask(end_outside, end_outside);
    packed_end = _mm512_mask_blend_epi64(end_in_cube, _mm512_set1_epi64(-1), packed_end);

    // Rays of known length: the end in the cube, its point clear of the end cell's faces.
    const __m512d clear =
        _mm512_add_pd(clear_cells, _mm512_mul_pd(clear_per_length, _mm512_cvtps_pd(length)));
    const __m512d clear_far = _mm512_sub_pd(one, clear);
    __mmask8 counted = _kand_mask8(inside, end_in_cube);
    for (int a = 0; a < 3; ++a) {
      counted = _kand_mask8(counted, _mm512_cmp_pd_mask(in_end_cell[a], clear, _CMP_GT_OQ));
      counted = _kand_mask8(counted, _mm512_cmp_pd_mask(in_end_cell[a], clear_far, _CMP_LT_OQ));
    }
    // Steps to the end cell: the sum of the packed fields' differences (each field counts up).
    const __m512i apart = _mm512_sub_epi64(packed_end, packed_key);
    const __m512i steps = _mm512_add_epi64(
        _mm512_and_si512(apart, field),
        _mm512_add_epi64(_mm512_and_si512(_mm512_srli_epi64(apart, kAxisBits), field),
                         _mm512_and_si512(_mm512_srli_epi64(apart, 2 * kAxisBits), field)));
    // The cells before the end cell; a ray whose end cell is next to its first one visits none.
    const __m512i remaining = _mm512_sub_epi64(steps, _mm512_set1_epi64(1));
    const std::size_t counted_cells = std::size_t(_mm512_mask_reduce_add_epi64(counted, remaining));
    counted_steps_ += counted_cells;
    const __mmask8 queued =
        _kand_mask8(counted, _mm512_cmpgt_epi64_mask(remaining, _mm512_setzero_si512()));
    const __mmask8 checked = _kandn_mask8(counted, inside);
    // The origin's cell is the ray's first visited cell.
    _mm512_store_si512(bit_numbers, bit_number);
    for (unsigned e = _cvtmask8_u32(inside); e != 0; e &= e - 1) {
      const std::uint64_t u = std::uint64_t(bit_numbers[__builtin_ctz(e)]);
      words[u >> 6] |= std::uint64_t(1) << (u & 63);
    }

    // Each queue takes its lanes in lane order (appendDdaFields), then its own fields.
    if (queued != 0) {
      const std::size_t at = appendDdaFields(cq, queued, t_max, t_delta, packed_key, packed_mirror);
      _mm512_storeu_si512(cq.remaining.data() + at, _mm512_maskz_compress_epi64(queued, remaining));
      cq.cells += counted_cells;
    }
    if (checked != 0) {
      const std::size_t at = appendDdaFields(q, checked, t_max, t_delta, packed_key, packed_mirror);
      _mm512_storeu_pd(q.length.data() + at,
                       _mm512_maskz_compress_pd(checked, _mm512_cvtps_pd(length)));
      _mm512_storeu_si512(q.end.data() + at, _mm512_maskz_compress_epi64(checked, packed_end));
      _mm512_storeu_si512(q.ray.data() + at, _mm512_maskz_compress_epi64(checked, jobs_i));
    }
  }
}
#pragma GCC diagnostic pop

}  // namespace pvgrid::detail

#endif  // PVGRID_LANES
