#pragma once
/// \file LaneFeeder.h
/// What the DDA loops in AVX2 and AVX-512 lanes share (BatchTrace.cpp, NearTrace.cpp): the
/// started rays waiting for a lane, the lanes' states as they are spilled to memory, and the
/// LaneFeeder that starts rays, fills lanes, hands rays from the near pass on to the general
/// loop and marks far cells. x86-64 with GCC or Clang only (PVGRID_LANES). Private to the map
/// code.

#include <cstdint>
#include <limits>
#include <vector>

#include "LaneRays.h"
#include "RayMarks.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define PVGRID_LANES 1
#else
#define PVGRID_LANES 0
#endif

#if PVGRID_LANES

namespace pvgrid::detail {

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

/// The rays in the lanes of the near pass, in memory: the four-lane pass (traceNearInLanesAvx2)
/// spills them whenever a lane changes ray, the eight-lane one only to hand a ray on. A key is
/// packed and mirrored: x' | y' << 9 | z' << 18 relative to the cube's corner, an axis that steps
/// down counted from 255 (x' = 255 - x), so that every step adds one to a field and a step out of
/// the cube sets a field's ninth bit. `mirror` holds 255 in the fields counted down: key ^ mirror
/// then holds the cell's coordinates x | y << 9 | z << 18 while the cell lies in the cube
/// (NearFieldMarks::bitOf packs them 8 bits apart).
template <int N>
struct NearLanes {
  alignas(64) double tx[N], ty[N], tz[N];
  alignas(64) double dx[N], dy[N], dz[N];
  alignas(64) double length[N];
  /// The current cell, the end cell (-1 when it lies outside the cube) and the mirror, packed.
  alignas(64) std::int64_t key[N], end[N], mirror[N];
  /// The ray's index in the feeder's rays, and whether the lane holds a ray (-1) or none (0).
  alignas(64) std::int64_t ray[N], active[N];
};

/// Bits per axis of a packed key (the cube's 8 and a guard bit), the fields' guard bits, and the
/// largest coordinate in the cube.
constexpr int kAxisBits = 9;
constexpr std::int64_t kFieldGuards = (std::int64_t(1) << 8) |
                                      (std::int64_t(1) << (8 + kAxisBits)) |
                                      (std::int64_t(1) << (8 + 2 * kAxisBits));
constexpr std::int64_t kLastCell = std::int64_t(NearFieldMarks::kCells) - 1;
static_assert(NearFieldMarks::kCells == 256, "packed keys hold 8 bits per axis");

/// Sets the near-field bitmap bits of the N bit numbers just stored by a lanes' loop (lanes
/// that mark nothing hold the scratch word's bit), read back as scalars and split into word and
/// bit by shifts. The compiler barrier keeps GCC from taking word indices and bits out of the
/// vectors instead, with four extract instructions per lane, which cost 7-9 % of the
/// integration time.
template <int N>
inline __attribute__((always_inline)) void markBitNumbers(std::uint64_t* words,
                                                          const std::int64_t* bit_numbers) {
  asm volatile("" ::: "memory");
  for (int l = 0; l < N; ++l) {
    const std::uint64_t u = static_cast<std::uint64_t>(bit_numbers[l]);
    words[u >> 6] |= std::uint64_t(1) << (u & 63);
  }
}

/// startDda for the four jobs from `jobs` in the lanes of AVX2 registers: the same float and
/// double operations in the same order, lane by lane (IEEE arithmetic is exact per lane, and
/// nothing is fused), so each `s[l]` and `started[l]` equal startDda's (LaneFeeder.cpp).
void startDdaInLanes(const TraceJob* jobs, double resolution, double inv_resolution, DdaStart* s,
                     int* started);

/// What the lanes share: the started rays, the cube, the far cells of each lane and the counts.
class LaneFeeder {
 public:
  LaneFeeder(LaneBuffers& buffers, double resolution, double inv_resolution, NearFieldMarks& near,
             SweepMarks& marks, std::size_t& steps, std::size_t& skipped)
      : rays_(buffers.rays),
        near_rays_(buffers.near_rays),
        counted_rays_(buffers.counted_rays),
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
  /// Adds the chunk's ray steps and skipped rays to the thread's counts.
  ~LaneFeeder() {
    steps_ += counted_steps_;
    skipped_ += counted_skipped_;
  }
  LaneFeeder(const LaneFeeder&) = delete;
  LaneFeeder& operator=(const LaneFeeder&) = delete;

  /// Starts every job's DDA (one loop, so the divisions of consecutive rays overlap) and visits
  /// each started ray's first cell; the rays then wait for a lane.
  void start(const std::vector<TraceJob>& jobs) {
    rays_.clear();
    far_rays_.clear();
    all_crisp_ = true;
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
        ++counted_skipped_;
        continue;
      }
      if (started == 0)
        continue;
      ++counted_steps_;
      if (!cursor_.mark(s.key))
        markFarCells(&s.key, 1, marks_);
      rays_.push_back(laneRayOf(s, job.stop));
    }
    splitIntoParts(kLanes);
  }

  /// start() for crisp jobs (allCrisp(jobs)) on CPUs with AVX-512 F and DQ, eight rays at a
  /// time, straight into the near pass's queue in its order (queueNearRays'), with the same
  /// arithmetic as startDda in every lane; rays that start outside the cube wait for the far
  /// pass. Rays whose end point lies in the cube and clear of its cell's faces go to the queue
  /// of rays of known length (CountedNearQueue), the others to NearQueue.
  /// traceNearInLanesAvx512 then runs without queueNearRays (NearStart.cpp).
  void startNearInLanesAvx512(const std::vector<TraceJob>& jobs);

  /// True when no job has a stop distance (crisp rays: the near pass may trace them all).
  static bool allCrisp(const std::vector<TraceJob>& jobs) {
    for (const TraceJob& job : jobs) {
      if (job.stop != std::numeric_limits<double>::infinity())
        return false;
    }
    return true;
  }

  /// True when every started ray visits all its cells (no stop distance: crisp rays), so the
  /// near pass may trace them.
  bool allCrisp() const { return all_crisp_; }

  /// Makes the rays the near pass handed on the rays to trace.
  void beginFarPass() {
    rays_.swap(far_rays_);
    far_rays_.clear();
    splitIntoParts(kLanes);
  }

  /// Puts the next ray of the near pass's queue (queueNearRays) in lane l, or makes the lane
  /// inactive when the queue is used up.
  template <int N>
  void takeNearRay(NearLanes<N>& lanes, int l) {
    if (near_next_ == near_rays_.size) {
      lanes.active[l] = 0;
      return;
    }
    const std::size_t i = near_next_++;
    const NearQueue& q = near_rays_;
    lanes.tx[l] = q.tx[i];
    lanes.ty[l] = q.ty[i];
    lanes.tz[l] = q.tz[i];
    lanes.dx[l] = q.dx[i];
    lanes.dy[l] = q.dy[i];
    lanes.dz[l] = q.dz[i];
    lanes.length[l] = q.length[i];
    lanes.key[l] = q.key[i];
    lanes.end[l] = q.end[i];
    lanes.mirror[l] = q.mirror[i];
    lanes.active[l] = -1;
    lanes.ray[l] = q.ray[i];
  }

  /// The near pass's queue, as queueNearRays leaves it (for a pass that takes rays from it
  /// itself).
  const NearQueue& nearQueue() const { return near_rays_; }
  /// The eight-lane pass's rays of known length, as startNearInLanesAvx512 leaves them.
  const CountedNearQueue& countedQueue() const { return counted_rays_; }

  /// Puts the started rays, in the near pass's form, in its queue (near_rays of the buffers),
  /// taken from `parts` parts of the chunk in turn (as many as the pass has lanes), so that
  /// lanes refilled at about the same time get rays from different parts (neighbouring beams
  /// mark the same bitmap words); rays that start outside the cube are handed on at once.
  /// Converting them in one loop beforehand is cheaper than converting each as its lane takes
  /// it.
  void queueNearRays(int parts) {
    splitIntoParts(parts);
    near_rays_.reset(rays_.size());
    near_next_ = 0;
    for (bool any = true; any;) {
      any = false;
      for (int p = 0; p < parts; ++p) {
        if (next_[p] == last_[p])
          continue;
        any = true;
        queueNearRay(next_[p]++);
      }
    }
  }

  /// Puts started ray i in the near pass's queue in its form, or hands it on to the far pass
  /// when it starts outside the cube.
  void queueNearRay(std::size_t i) {
    const LaneRay& r = rays_[i];
    if (((r.kx | r.ky | r.kz) & ~kLastCell) != 0) {
      far_rays_.push_back(r);
      return;
    }
    const std::int64_t mx = r.sx < 0 ? kLastCell : 0;
    const std::int64_t my = r.sy < 0 ? kLastCell : 0;
    const std::int64_t mz = r.sz < 0 ? kLastCell : 0;
    const std::int64_t ex = r.sx < 0 ? kLastCell - r.ex : r.ex;
    const std::int64_t ey = r.sy < 0 ? kLastCell - r.ey : r.ey;
    const std::int64_t ez = r.sz < 0 ? kLastCell - r.ez : r.ez;
    NearQueue& q = near_rays_;
    const std::size_t n = q.size++;
    q.tx[n] = r.tx;
    q.ty[n] = r.ty;
    q.tz[n] = r.tz;
    q.dx[n] = r.dx;
    q.dy[n] = r.dy;
    q.dz[n] = r.dz;
    q.length[n] = r.length;
    q.key[n] = pack(r.kx ^ mx, r.ky ^ my, r.kz ^ mz);
    q.end[n] = ((ex | ey | ez) & ~kLastCell) == 0 ? pack(ex, ey, ez) : -1;
    q.mirror[n] = pack(mx, my, mz);
    q.ray[n] = std::int64_t(i);
  }

  /// Lane l's ray has stepped out of the cube (its state is the one after the step): unless
  /// that cell is its end cell, visits it and hands the ray on to the far pass. Returns whether
  /// the cell was visited.
  template <int N>
  bool handOn(const NearLanes<N>& lanes, int l) {
    LaneRay r = jobs_ != nullptr ? laneRayOfJob(std::size_t(lanes.ray[l]))
                                 : rays_[std::size_t(lanes.ray[l])];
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
  void addSteps(std::size_t visited) { counted_steps_ += visited; }

 private:
  static constexpr std::size_t kNoRay = ~std::size_t(0);

  /// A started ray waiting for a lane, keys relative to the cube.
  LaneRay laneRayOf(const DdaStart& s, double stop) const {
    const VoxelKey& base = cursor_.base_cell;
    return {s.t_max[0],
            s.t_max[1],
            s.t_max[2],
            s.t_delta[0],
            s.t_delta[1],
            s.t_delta[2],
            s.length,
            stop,
            std::int64_t(s.key.x) - base.x,
            std::int64_t(s.key.y) - base.y,
            std::int64_t(s.key.z) - base.z,
            s.step[0],
            s.step[1],
            s.step[2],
            std::int64_t(s.key_end.x) - base.x,
            std::int64_t(s.key_end.y) - base.y,
            std::int64_t(s.key_end.z) - base.z,
            s.remaining,
            maxVisitedCells(s.key, s.key_end)};
  }

  /// Job j of startNearInLanesAvx512's jobs as a started ray (it was started there).
  LaneRay laneRayOfJob(std::size_t j) const {
    const TraceJob& job = (*jobs_)[j];
    DdaStart s{};
    startDda(job.origin, job.end, resolution_, inv_resolution_, job.stop, s);
    return laneRayOf(s, job.stop);
  }

  static std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return x | (y << kAxisBits) | (z << (2 * kAxisBits));
  }

  /// Lane l takes its rays from part l of the chunk, one part per lane: neighbouring beams
  /// cross the same cells, and lanes marking one bitmap word in the same iteration wait for
  /// each other's stores.
  void splitIntoParts(int parts) {
    parts_ = parts;
    const std::size_t n = rays_.size();
    for (int l = 0; l < parts; ++l) {
      next_[l] = n * std::size_t(l) / std::size_t(parts);
      last_[l] = n * std::size_t(l + 1) / std::size_t(parts);
    }
  }

  /// The index of the next ray of lane l's part (of the part with most rays left once its own
  /// is done), or kNoRay when none is left.
  std::size_t takeRay(int l) {
    int part = l;
    if (next_[part] == last_[part]) {
      for (int p = 0; p < parts_; ++p) {
        if (last_[p] - next_[p] > last_[part] - next_[part])
          part = p;
      }
      if (next_[part] == last_[part])
        return kNoRay;
    }
    return next_[part]++;
  }

  std::vector<LaneRay>& rays_;
  /// The jobs when startNearInLanesAvx512 started them (the near queue's `ray` is then a job's
  /// index), else null.
  const std::vector<TraceJob>* jobs_ = nullptr;
  NearQueue& near_rays_;
  CountedNearQueue& counted_rays_;
  /// The next ray of near_rays_ to put in a lane.
  std::size_t near_next_ = 0;
  std::vector<LaneRay>& far_rays_;
  std::vector<VoxelKey>* far_;
  double resolution_;
  double inv_resolution_;
  NearFieldMarks::Cursor cursor_;
  SweepMarks& marks_;
  std::size_t& steps_;
  std::size_t& skipped_;
  /// The counts of this chunk, added to steps_ and skipped_ at the end: those are elements of
  /// one vector per thread, so counting into them ray by ray made two threads write one cache
  /// line all the time.
  std::size_t counted_steps_ = 0;
  std::size_t counted_skipped_ = 0;
  /// Lane l's part of rays_: [next_[l], last_[l]).
  std::size_t next_[kMaxLanes] = {};
  std::size_t last_[kMaxLanes] = {};
  int parts_ = kLanes;
  VoxelKey* out_[kLanes];
  bool all_crisp_ = true;
};

/// The general lanes' loop (BatchTrace.cpp): the started rays, any stop distance, far cells.
void traceInLanesAvx2(LaneFeeder& feeder);
/// The near pass for crisp rays in four AVX2 lanes (NearTrace.cpp).
void traceNearInLanesAvx2(LaneFeeder& feeder);
/// The near pass in eight AVX-512 lanes (NearTrace.cpp); needs AVX-512 F, DQ and VBMI, and BMI2.
void traceNearInLanesAvx512(LaneFeeder& feeder);

}  // namespace pvgrid::detail

#endif  // PVGRID_LANES
