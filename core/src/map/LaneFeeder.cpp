/// \file LaneFeeder.cpp
/// startDdaInLanes: four rays' DDA starts in AVX2 lanes.

#include "LaneFeeder.h"

#if PVGRID_LANES

namespace pvgrid::detail {

__attribute__((target("avx2"))) void startDdaInLanes(const TraceJob* jobs, double resolution,
                                                     double inv_resolution, DdaStart* s,
                                                     int* started) {
  alignas(16) float origin[3][kLanes], end[3][kLanes];
  for (int l = 0; l < kLanes; ++l) {
    for (int i = 0; i < 3; ++i) {
      origin[i][l] = jobs[l].origin[i];
      end[i][l] = jobs[l].end[i];
    }
  }
  const __m256d inv = _mm256_set1_pd(inv_resolution);
  const __m256d res = _mm256_set1_pd(resolution);
  const __m256d low = _mm256_set1_pd(-kMaxCellIndex);
  const __m256d high = _mm256_set1_pd(kMaxCellIndex);
  const __m256d half_cell = _mm256_set1_pd(static_cast<float>(resolution * 0.5));
  const __m256d zero = _mm256_setzero_pd();
  const __m256d none = _mm256_set1_pd(std::numeric_limits<double>::max());
  const __m256d sign = _mm256_set1_pd(-0.0);
  __m128 o[3], d[3];
  __m256d key[3], key_end[3];
  __m256d in_grid = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  for (int i = 0; i < 3; ++i) {
    o[i] = _mm_load_ps(origin[i]);
    const __m128 e = _mm_load_ps(end[i]);
    d[i] = _mm_sub_ps(e, o[i]);
    // cellIndexChecked: floor(inv_resolution * coordinate) within +-kMaxCellIndex (NaN fails).
    key[i] = _mm256_floor_pd(_mm256_mul_pd(inv, _mm256_cvtps_pd(o[i])));
    key_end[i] = _mm256_floor_pd(_mm256_mul_pd(inv, _mm256_cvtps_pd(e)));
    in_grid = _mm256_and_pd(in_grid, _mm256_and_pd(_mm256_cmp_pd(key[i], low, _CMP_GE_OQ),
                                                   _mm256_cmp_pd(key[i], high, _CMP_LE_OQ)));
    in_grid = _mm256_and_pd(in_grid, _mm256_and_pd(_mm256_cmp_pd(key_end[i], low, _CMP_GE_OQ),
                                                   _mm256_cmp_pd(key_end[i], high, _CMP_LE_OQ)));
  }
  // octomapNorm in float, square-rooted in double, and the float direction.
  const __m128 sq = _mm_add_ps(_mm_add_ps(_mm_mul_ps(d[0], d[0]), _mm_mul_ps(d[1], d[1])),
                               _mm_mul_ps(d[2], d[2]));
  const __m128 length = _mm256_cvtpd_ps(_mm256_sqrt_pd(_mm256_cvtps_pd(sq)));
  alignas(32) double t_max[3][kLanes], t_delta[3][kLanes], keys[3][kLanes], keys_end[3][kLanes];
  alignas(32) double lengths[kLanes], directions[3][kLanes], in_grid_lanes[kLanes];
  for (int i = 0; i < 3; ++i) {
    const __m256d dir = _mm256_cvtps_pd(_mm_div_ps(d[i], length));
    const __m256d moving = _mm256_cmp_pd(dir, zero, _CMP_NEQ_OQ);
    // The border of the origin's cell ahead: its centre plus half a cell (as a float) ahead.
    const __m256d ahead = _mm256_or_pd(half_cell, _mm256_and_pd(sign, dir));
    const __m256d border =
        _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(key[i], _mm256_set1_pd(0.5)), res), ahead);
    const __m256d tm = _mm256_div_pd(_mm256_sub_pd(border, _mm256_cvtps_pd(o[i])), dir);
    const __m256d td = _mm256_div_pd(res, _mm256_andnot_pd(sign, dir));
    _mm256_store_pd(t_max[i], _mm256_blendv_pd(none, tm, moving));
    _mm256_store_pd(t_delta[i], _mm256_blendv_pd(none, td, moving));
    _mm256_store_pd(directions[i], dir);
    _mm256_store_pd(keys[i], key[i]);
    _mm256_store_pd(keys_end[i], key_end[i]);
  }
  _mm256_store_pd(lengths, _mm256_cvtps_pd(length));
  _mm256_store_pd(in_grid_lanes, in_grid);
  for (int l = 0; l < kLanes; ++l) {
    started[l] = -1;
    if (in_grid_lanes[l] == 0.0)
      continue;
    DdaStart& r = s[l];
    r.key = {std::int32_t(keys[0][l]), std::int32_t(keys[1][l]), std::int32_t(keys[2][l])};
    r.key_end = {std::int32_t(keys_end[0][l]), std::int32_t(keys_end[1][l]),
                 std::int32_t(keys_end[2][l])};
    started[l] = 0;
    if (r.key == r.key_end || !(lengths[l] > 0.0) || !(jobs[l].stop > 0.0))
      continue;
    r.remaining = 0;
    for (int i = 0; i < 3; ++i) {
      r.step[i] = directions[i][l] > 0.0 ? 1 : (directions[i][l] < 0.0 ? -1 : 0);
      r.t_max[i] = t_max[i][l];
      r.t_delta[i] = t_delta[i][l];
      r.remaining += long(r.step[i]) * (long(r.key_end[i]) - r.key[i]);
    }
    r.length = lengths[l];
    started[l] = 1;
  }
}

}  // namespace pvgrid::detail

#endif  // PVGRID_LANES
