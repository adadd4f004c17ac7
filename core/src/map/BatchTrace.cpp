/// \file BatchTrace.cpp
/// traceAndMarkAll: the DDA of many rays, four at a time in the lanes of AVX2 registers where the
/// CPU has them. A ray's DDA is bound by its unpredictable choice of the axis to step; with one
/// ray per lane the choice becomes a mask and the four rays advance together, branch-free. Each
/// lane does the scalar loop's arithmetic (the same double additions and comparisons, no fused
/// multiply-add), so the cells are OctoMap's, bit for bit. The lanes differ from the scalar loop
/// only where that cannot change a result: the axes not stepped add +0.0, _mm256_min_pd differs
/// from std::min only for NaN (t is never NaN), and crisp rays compare t_entry with +infinity. A
/// lane whose ray ends takes the next ray of the chunk. Cells in the near-field cube are marked in
/// its bitmap in the loop; the others are kept per lane and marked in the hashed blocks when the
/// lane's buffer cannot hold the next ray's cells or the chunk ends. PVGRID_SCALAR_DDA=1 in the
/// environment selects the scalar loop (tests).

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "RayMarks.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define PVGRID_BATCH_TRACE_AVX2 1
#else
#define PVGRID_BATCH_TRACE_AVX2 0
#endif

namespace pvgrid::detail {
namespace {

void traceOneByOne(const std::vector<TraceJob>& jobs, double resolution, double inv_resolution,
                   NearFieldMarks& near, SweepMarks& marks, std::size_t& steps,
                   std::size_t& skipped) {
  // Kept per thread from chunk to chunk (traceAndMark grows it as a ray needs).
  thread_local std::vector<VoxelKey> buffer(4096);
  for (const TraceJob& job : jobs) {
    const long visited = traceAndMark(job.origin, job.end, resolution, inv_resolution, job.stop,
                                      buffer, near, marks);
    if (visited < 0)
      ++skipped;
    else
      steps += static_cast<std::size_t>(visited);
  }
}

#if PVGRID_BATCH_TRACE_AVX2

constexpr int kLanes = 4;

/// The rays in the lanes, spilled to memory when a lane changes ray. Keys are relative to the
/// near-field cube's corner, so a key is its bitmap coordinate.
struct Lanes {
  alignas(32) double tx[kLanes], ty[kLanes], tz[kLanes];
  alignas(32) double dx[kLanes], dy[kLanes], dz[kLanes];
  alignas(32) double length[kLanes], stop[kLanes];
  alignas(32) std::int64_t kx[kLanes], ky[kLanes], kz[kLanes];
  alignas(32) std::int64_t sx[kLanes], sy[kLanes], sz[kLanes];
  alignas(32) std::int64_t ex[kLanes], ey[kLanes], ez[kLanes];
  alignas(32) std::int64_t remaining[kLanes], active[kLanes];
};

/// A started ray waiting for a lane (DdaStart, keys relative to the cube).
struct LaneRay {
  double tx, ty, tz, dx, dy, dz, length, stop;
  std::int64_t kx, ky, kz, sx, sy, sz, ex, ey, ez, remaining;
  /// Most cells the ray visits (maxVisitedCells).
  std::size_t bound;
};

/// The buffers of LaneFeeder, kept per thread from chunk to chunk (a chunk takes a few hundred
/// microseconds; allocating them anew took several percent of that).
struct LaneBuffers {
  std::vector<LaneRay> rays;
  /// The rays the near pass handed on (they left the cube, or started outside it).
  std::vector<LaneRay> far_rays;
  std::vector<VoxelKey> far[kLanes];
};

/// The rays in the lanes of the near pass (traceNearInLanesAvx2), spilled to memory when a lane
/// changes ray. A key is packed and mirrored: x' | y' << 9 | z' << 18 relative to the cube's
/// corner, an axis that steps down counted from 255 (x' = 255 - x), so that every step adds one
/// to a field and a step out of the cube sets a field's ninth bit. `mirror` holds 255 in the
/// fields counted down: key ^ mirror is then the cell's bit number in the near-field bitmap
/// (NearFieldMarks::bitOf) while the cell lies in the cube.
struct NearLanes {
  alignas(32) double tx[kLanes], ty[kLanes], tz[kLanes];
  alignas(32) double dx[kLanes], dy[kLanes], dz[kLanes];
  alignas(32) double length[kLanes];
  /// The current cell, the end cell (-1 when it lies outside the cube) and the mirror, packed.
  alignas(32) std::int64_t key[kLanes], end[kLanes], mirror[kLanes];
  /// The ray's index in the feeder's rays, and whether the lane holds a ray (-1) or none (0).
  alignas(32) std::int64_t ray[kLanes], active[kLanes];
};

/// Bits per axis of a packed key (NearFieldMarks::kAxisBits), the fields' ninth bits, and the
/// largest coordinate in the cube.
constexpr int kAxisBits = NearFieldMarks::kAxisBits;
constexpr std::int64_t kFieldGuards = (std::int64_t(1) << 8) |
                                      (std::int64_t(1) << (8 + kAxisBits)) |
                                      (std::int64_t(1) << (8 + 2 * kAxisBits));
constexpr std::int64_t kLastCell = std::int64_t(NearFieldMarks::kCells) - 1;
static_assert(NearFieldMarks::kCells == 256, "packed keys hold 8 bits per axis");

/// startDda for the four jobs from `jobs` in the lanes of AVX2 registers: the same float and
/// double operations in the same order, lane by lane (IEEE arithmetic is exact per lane, and
/// nothing is fused), so each `s[l]` and `started[l]` equal startDda's.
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
    if (r.key == r.key_end || !(jobs[l].stop > 0.0))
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

/// What the lanes share: the started rays, the cube, the far cells of each lane and the counts.
class LaneFeeder {
 public:
  LaneFeeder(LaneBuffers& buffers, double resolution, double inv_resolution, NearFieldMarks& near,
             SweepMarks& marks, std::size_t& steps, std::size_t& skipped)
      : rays_(buffers.rays),
        far_rays_(buffers.far_rays),
        far_(buffers.far),
        resolution_(resolution),
        inv_resolution_(inv_resolution),
        cursor_(near.cursor()),
        marks_(marks),
        steps_(steps),
        skipped_(skipped) {
    for (int l = 0; l < kLanes; ++l) {
      if (far_[l].size() < 4096)
        far_[l].resize(4096);
      out_[l] = far_[l].data();
    }
  }

  /// Starts every job's DDA (one loop, so the divisions of consecutive rays overlap) and visits
  /// each started ray's first cell; the rays then wait for a lane.
  void start(const std::vector<TraceJob>& jobs) {
    rays_.clear();
    far_rays_.clear();
    all_crisp_ = true;
    const VoxelKey& base = cursor_.base_cell;
    DdaStart starts[kLanes];
    int started_lanes[kLanes];
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      const TraceJob& job = jobs[j];
      all_crisp_ = all_crisp_ && job.stop == std::numeric_limits<double>::infinity();
      // Four rays are started together (startDdaInLanes), the tail one by one.
      const std::size_t lane = j % kLanes;
      if (lane == 0 && j + kLanes <= jobs.size())
        startDdaInLanes(&jobs[j], resolution_, inv_resolution_, starts, started_lanes);
      DdaStart& s = starts[lane];
      const int started =
          j - lane + kLanes <= jobs.size()
              ? started_lanes[lane]
              : startDda(job.origin, job.end, resolution_, inv_resolution_, job.stop, s);
      if (started < 0) {
        ++skipped_;
        continue;
      }
      if (started == 0)
        continue;
      ++steps_;
      if (!cursor_.mark(s.key))
        markFarCells(&s.key, 1, marks_);
      rays_.push_back({s.t_max[0], s.t_max[1], s.t_max[2], s.t_delta[0], s.t_delta[1], s.t_delta[2],
                       s.length, job.stop, std::int64_t(s.key.x) - base.x,
                       std::int64_t(s.key.y) - base.y, std::int64_t(s.key.z) - base.z, s.step[0],
                       s.step[1], s.step[2], std::int64_t(s.key_end.x) - base.x,
                       std::int64_t(s.key_end.y) - base.y, std::int64_t(s.key_end.z) - base.z,
                       s.remaining, maxVisitedCells(s.key, s.key_end)});
    }
    splitIntoParts();
  }

  /// True when every started ray visits all its cells (no stop distance: crisp rays), so the
  /// near pass may trace them.
  bool allCrisp() const { return all_crisp_; }

  /// Makes the rays the near pass handed on the rays to trace.
  void beginFarPass() {
    rays_.swap(far_rays_);
    far_rays_.clear();
    splitIntoParts();
  }

  /// As refill, for the near pass: a ray that starts outside the cube is handed on at once.
  void refillNear(NearLanes& lanes, int l) {
    for (;;) {
      const std::size_t i = takeRay(l);
      if (i == kNoRay) {
        lanes.active[l] = 0;
        return;
      }
      const LaneRay& r = rays_[i];
      if (((r.kx | r.ky | r.kz) & ~kLastCell) != 0) {
        far_rays_.push_back(r);
        continue;
      }
      const std::int64_t mx = r.sx < 0 ? kLastCell : 0;
      const std::int64_t my = r.sy < 0 ? kLastCell : 0;
      const std::int64_t mz = r.sz < 0 ? kLastCell : 0;
      const std::int64_t ex = r.sx < 0 ? kLastCell - r.ex : r.ex;
      const std::int64_t ey = r.sy < 0 ? kLastCell - r.ey : r.ey;
      const std::int64_t ez = r.sz < 0 ? kLastCell - r.ez : r.ez;
      lanes.tx[l] = r.tx;
      lanes.ty[l] = r.ty;
      lanes.tz[l] = r.tz;
      lanes.dx[l] = r.dx;
      lanes.dy[l] = r.dy;
      lanes.dz[l] = r.dz;
      lanes.length[l] = r.length;
      lanes.key[l] = pack(r.kx ^ mx, r.ky ^ my, r.kz ^ mz);
      lanes.end[l] = ((ex | ey | ez) & ~kLastCell) == 0 ? pack(ex, ey, ez) : -1;
      lanes.mirror[l] = pack(mx, my, mz);
      lanes.active[l] = -1;
      lanes.ray[l] = std::int64_t(i);
      return;
    }
  }

  /// Lane l's ray has stepped out of the cube (its state is the one after the step): unless
  /// that cell is its end cell, visits it and hands the ray on to the far pass. Returns whether
  /// the cell was visited.
  bool handOn(const NearLanes& lanes, int l) {
    LaneRay r = rays_[std::size_t(lanes.ray[l])];
    const std::int64_t key = lanes.key[l];
    const std::int64_t field = (std::int64_t(1) << kAxisBits) - 1;
    const std::int64_t x = key & field;
    const std::int64_t y = (key >> kAxisBits) & field;
    const std::int64_t z = (key >> (2 * kAxisBits)) & field;
    r.kx = r.sx < 0 ? kLastCell - x : x;
    r.ky = r.sy < 0 ? kLastCell - y : y;
    r.kz = r.sz < 0 ? kLastCell - z : z;
    if (r.kx == r.ex && r.ky == r.ey && r.kz == r.ez)
      return false;
    r.tx = lanes.tx[l];
    r.ty = lanes.ty[l];
    r.tz = lanes.tz[l];
    r.remaining = r.sx * (r.ex - r.kx) + r.sy * (r.ey - r.ky) + r.sz * (r.ez - r.kz);
    const VoxelKey& base = cursor_.base_cell;
    const VoxelKey cell{static_cast<std::int32_t>(r.kx + base.x),
                        static_cast<std::int32_t>(r.ky + base.y),
                        static_cast<std::int32_t>(r.kz + base.z)};
    const VoxelKey end{static_cast<std::int32_t>(r.ex + base.x),
                       static_cast<std::int32_t>(r.ey + base.y),
                       static_cast<std::int32_t>(r.ez + base.z)};
    r.bound = maxVisitedCells(cell, end);
    markFarCells(&cell, 1, marks_);
    far_rays_.push_back(r);
    return true;
  }

  /// The cube's bitmap (with its scratch word at NearFieldMarks::kScratchWord).
  std::uint64_t* words() const { return cursor_.words; }

  /// Keeps a cell of lane l's ray that lies outside the cube (key relative to the cube).
  void keepFar(int l, std::int64_t x, std::int64_t y, std::int64_t z) {
    const VoxelKey& base = cursor_.base_cell;
    *out_[l]++ =
        VoxelKey{static_cast<std::int32_t>(x + base.x), static_cast<std::int32_t>(y + base.y),
                 static_cast<std::int32_t>(z + base.z)};
  }

  /// Puts the next waiting ray of lane l's part in lane l (of the part with most rays left once
  /// its own is done), or makes the lane inactive when none is left.
  void refill(Lanes& lanes, int l) {
    const std::size_t i = takeRay(l);
    if (i == kNoRay) {
      lanes.active[l] = 0;
      return;
    }
    const LaneRay& r = rays_[i];
    // Far cells of several rays share the lane's buffer (each ray's cells stay consecutive).
    if (std::size_t(far_[l].data() + far_[l].size() - out_[l]) < r.bound) {
      flushFar(l);
      if (far_[l].size() < r.bound) {
        far_[l].resize(2 * r.bound);
        out_[l] = far_[l].data();
      }
    }
    lanes.tx[l] = r.tx;
    lanes.ty[l] = r.ty;
    lanes.tz[l] = r.tz;
    lanes.dx[l] = r.dx;
    lanes.dy[l] = r.dy;
    lanes.dz[l] = r.dz;
    lanes.length[l] = r.length;
    lanes.stop[l] = r.stop;
    lanes.kx[l] = r.kx;
    lanes.ky[l] = r.ky;
    lanes.kz[l] = r.kz;
    lanes.sx[l] = r.sx;
    lanes.sy[l] = r.sy;
    lanes.sz[l] = r.sz;
    lanes.ex[l] = r.ex;
    lanes.ey[l] = r.ey;
    lanes.ez[l] = r.ez;
    lanes.remaining[l] = r.remaining;
    lanes.active[l] = -1;
  }

  /// Marks the far cells kept by lane l.
  void flushFar(int l) {
    markFarCells(far_[l].data(), out_[l] - far_[l].data(), marks_);
    out_[l] = far_[l].data();
  }

  /// Adds cells visited in the lanes.
  void addSteps(std::size_t visited) { steps_ += visited; }

 private:
  static constexpr std::size_t kNoRay = ~std::size_t(0);

  static std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return x | (y << kAxisBits) | (z << (2 * kAxisBits));
  }

  /// Lane l takes its rays from part l of the chunk: neighbouring beams cross the same cells,
  /// and four lanes marking one bitmap word in the same iteration wait for each other's stores.
  void splitIntoParts() {
    const std::size_t n = rays_.size();
    for (int l = 0; l < kLanes; ++l) {
      next_[l] = n * std::size_t(l) / kLanes;
      last_[l] = n * std::size_t(l + 1) / kLanes;
    }
  }

  /// The index of the next ray of lane l's part (of the part with most rays left once its own
  /// is done), or kNoRay when none is left.
  std::size_t takeRay(int l) {
    int part = l;
    if (next_[part] == last_[part]) {
      for (int p = 0; p < kLanes; ++p) {
        if (last_[p] - next_[p] > last_[part] - next_[part])
          part = p;
      }
      if (next_[part] == last_[part])
        return kNoRay;
    }
    return next_[part]++;
  }

  std::vector<LaneRay>& rays_;
  std::vector<LaneRay>& far_rays_;
  std::vector<VoxelKey>* far_;
  double resolution_;
  double inv_resolution_;
  NearFieldMarks::Cursor cursor_;
  SweepMarks& marks_;
  std::size_t& steps_;
  std::size_t& skipped_;
  /// Lane l's part of rays_: [next_[l], last_[l]).
  std::size_t next_[kLanes] = {};
  std::size_t last_[kLanes] = {};
  VoxelKey* out_[kLanes];
  bool all_crisp_ = true;
};

// The loop is written with intrinsics in one function: GCC does not carry a function's target
// attribute into lambdas or helpers, and compiling the whole file with -mavx2 would let AVX2
// copies of inline library functions replace the portable ones at link time. (An AVX-512VL
// version, with mask registers and 32 vector registers, measured no faster on this machine.)

/// The lanes' loop: masks are vectors of all-ones or all-zeros lanes.
__attribute__((target("avx2"))) void traceInLanesAvx2(LaneFeeder& feeder) {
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
  const __m256i low6 = _mm256_set1_epi64x(63);
  const __m256i scratch = _mm256_set1_epi64x(NearFieldMarks::kScratchWord);
  alignas(32) std::int64_t word_index[kLanes];
  alignas(32) std::int64_t bits[kLanes];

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

      // Near-field marks: bit x & 63 of word x >> 6 | y << 3 | z << 12 (NearFieldMarks::bitOf).
      // Lanes that mark nothing OR into the scratch word.
      const __m256i any = _mm256_or_si256(_mm256_or_si256(kx, ky), kz);
      const __m256i inside = _mm256_cmpeq_epi64(_mm256_and_si256(any, outside), zero);
      const __m256i mark = _mm256_and_si256(visit, inside);
      const __m256i word =
          _mm256_or_si256(_mm256_or_si256(_mm256_srli_epi64(kx, 6), _mm256_slli_epi64(ky, 3)),
                          _mm256_slli_epi64(kz, 12));
      const __m256i bit = _mm256_and_si256(kx, low6);
      _mm256_store_si256(reinterpret_cast<__m256i*>(word_index),
                         _mm256_blendv_epi8(scratch, word, mark));
      _mm256_store_si256(reinterpret_cast<__m256i*>(bits), _mm256_sllv_epi64(one, bit));
      words[word_index[0]] |= static_cast<std::uint64_t>(bits[0]);
      words[word_index[1]] |= static_cast<std::uint64_t>(bits[1]);
      words[word_index[2]] |= static_cast<std::uint64_t>(bits[2]);
      words[word_index[3]] |= static_cast<std::uint64_t>(bits[3]);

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
  alignas(32) std::int64_t counts[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(counts), visited);
  feeder.addSteps(std::size_t(counts[0] + counts[1] + counts[2] + counts[3]));
  for (int l = 0; l < kLanes; ++l)
    feeder.flushFar(l);
}

/// The near pass: the lanes' loop for crisp rays while they stay in the near-field cube, with
/// the keys packed and mirrored (NearLanes), so a step is one add, the end test one compare,
/// the cube test one AND and the bit number one XOR. A ray that steps out of the cube is handed
/// on (LaneFeeder::handOn) to traceInLanesAvx2, which marks the far cells.
__attribute__((target("avx2"))) void traceNearInLanesAvx2(LaneFeeder& feeder) {
  alignas(32) NearLanes lanes = {};
  for (int l = 0; l < kLanes; ++l)
    feeder.refillNear(lanes, l);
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
  const __m256i low6 = _mm256_set1_epi64x(63);
  const __m256i scratch = _mm256_set1_epi64x(NearFieldMarks::kScratchWord);
  alignas(32) std::int64_t word_index[kLanes];
  alignas(32) std::int64_t bits[kLanes];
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
      const __m256i bit_number = _mm256_xor_si256(key, mirror);
      _mm256_store_si256(reinterpret_cast<__m256i*>(word_index),
                         _mm256_blendv_epi8(scratch, _mm256_srli_epi64(bit_number, 6), mark));
      _mm256_store_si256(reinterpret_cast<__m256i*>(bits),
                         _mm256_sllv_epi64(one, _mm256_and_si256(bit_number, low6)));
      words[word_index[0]] |= static_cast<std::uint64_t>(bits[0]);
      words[word_index[1]] |= static_cast<std::uint64_t>(bits[1]);
      words[word_index[2]] |= static_cast<std::uint64_t>(bits[2]);
      words[word_index[3]] |= static_cast<std::uint64_t>(bits[3]);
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
      feeder.refillNear(lanes, l);
    }
  }
  alignas(32) std::int64_t counts[kLanes];
  _mm256_store_si256(reinterpret_cast<__m256i*>(counts), visited);
  feeder.addSteps(std::size_t(counts[0] + counts[1] + counts[2] + counts[3]) - not_visited);
}

bool cpuHasAvx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}

#endif  // PVGRID_BATCH_TRACE_AVX2

bool lanesEnabled() {
#if PVGRID_BATCH_TRACE_AVX2
  const char* scalar = std::getenv("PVGRID_SCALAR_DDA");
  return cpuHasAvx2() && !(scalar != nullptr && *scalar != '\0' && *scalar != '0');
#else
  return false;
#endif
}

/// Whether traceAndMarkAll runs the four-lane DDA (the CPU has AVX2 and PVGRID_SCALAR_DDA is
/// unset or 0), decided once.
bool batchTraceUsesLanes() {
  static const bool enabled = lanesEnabled();
  return enabled;
}

}  // namespace

void traceAndMarkAll(const std::vector<TraceJob>& jobs, double resolution, double inv_resolution,
                     NearFieldMarks& near, SweepMarks& marks, std::size_t& steps,
                     std::size_t& skipped) {
#if PVGRID_BATCH_TRACE_AVX2
  if (batchTraceUsesLanes()) {
    thread_local LaneBuffers buffers;
    LaneFeeder feeder(buffers, resolution, inv_resolution, near, marks, steps, skipped);
    feeder.start(jobs);
    if (feeder.allCrisp()) {
      traceNearInLanesAvx2(feeder);
      feeder.beginFarPass();
    }
    traceInLanesAvx2(feeder);
    return;
  }
#endif
  traceOneByOne(jobs, resolution, inv_resolution, near, marks, steps, skipped);
}

}  // namespace pvgrid::detail
