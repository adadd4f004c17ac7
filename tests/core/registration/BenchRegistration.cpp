// bench_registration: runtime of a RegistrationSession per step and part, next to OctoMap's
// insertPointCloud of the same sweep at the same resolution (docs/registration.md). Not a test.
//
//   bench_registration DATASET [--filter F] [--method M] [--schedule L:D:N,L:D:N,...]
//                      [--target-leaf L] [--max-range R] [--no-octomap] [--perturb T,DEG]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#ifdef PVGRID_HAVE_OCTOMAP
#include <octomap/OcTree.h>
#endif

#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/pose/PoseTangent.h"
#include "pvgrid/registration/RegistrationSession.h"

using namespace pvgrid;

namespace {

std::vector<MatchStage> parseSchedule(const std::string& text) {
  std::vector<MatchStage> stages;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    MatchStage s;
    std::sscanf(item.c_str(), "%lf:%lf:%d", &s.voxel_leaf_size, &s.max_correspondence_distance,
                &s.max_iterations);
    stages.push_back(s);
  }
  return stages;
}

/// Moves stops 1.. by alternating offsets of `t` metres and `deg` degrees (odometry poses).
void perturb(Dataset& d, double t, double deg) {
  std::vector<Pose> poses;
  for (std::size_t k = 0; k < d.stops.size(); ++k)
    poses.push_back(d.odometryPose(k));
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double s = (k % 2) ? 1.0 : -1.0;
    const Pose offset = Pose::fromXyzRpy(s * t * 0.6, -s * t * 0.8, 0.0, degToRad(deg) * 0.3 * s,
                                         -degToRad(deg) * 0.3 * s, degToRad(deg) * s);
    poses[k] = poses[k].compose(offset);
  }
  for (std::size_t k = 1; k < poses.size(); ++k)
    d.stops[k].odometry = Pose::between(poses[k - 1], poses[k]);
}

constexpr const char* kUsage =
    "usage: bench_registration DATASET [options]\n"
    "Runs a RegistrationSession over DATASET and prints each step's time per part, its pose\n"
    "errors against the truth, and OctoMap's insertPointCloud of the same sweep.\n"
    "  --filter F             rbf, brf, odometry or matching\n"
    "  --method M             the scan matcher's method\n"
    "  --schedule L:D:N,...   match stages: voxel leaf, max correspondence distance, iterations\n"
    "  --target-leaf L        leaf of the match target (m)\n"
    "  --max-range R          beams matched up to R m\n"
    "  --sample-noise         the sample room's odometry and measurement noise floors\n"
    "  --cells                match against the map's occupied cells\n"
    "  --crisp                crisp occupancy instead of relaxed\n"
    "  --odometry-floor T,DEG odometry sigma floors (m, degrees)\n"
    "  --no-pose-sigma        the map's hits not spread by the pose uncertainty\n"
    "  --threshold P          occupied threshold of the accuracy figures\n"
    "  --spread S             Gaussian hit spread in sigmas\n"
    "  --tau T                relaxation tau\n"
    "  --truth                odometry from the true poses\n"
    "  --no-octomap           skip the OctoMap timing\n"
    "  --perturb T,DEG        move stops 1.. by alternating offsets\n";

int run(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_registration: %s\n", e.what());
    return 1;
  }
}

namespace {

int run(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  RegistrationOptions options;
  bool octomap = true;
  bool use_truth = false;
  double perturb_t = 0.0, perturb_deg = 0.0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return std::string(i + 1 < argc ? argv[++i] : ""); };
    if (a == "--filter")
      options.filter = next();
    else if (a == "--method")
      options.matcher.method = parseMatchMethod(next());
    else if (a == "--schedule")
      options.schedule = parseSchedule(next());
    else if (a == "--target-leaf")
      options.target_leaf_size = std::atof(next().c_str());
    else if (a == "--max-range")
      options.match_max_range = std::atof(next().c_str());
    else if (a == "--sample-noise") {
      options.filter_options.odometry_epsilon = 0.04;
      options.filter_options.odometry_floor_translation = 0.001;
      options.filter_options.odometry_floor_rotation = degToRad(0.01);
      options.filter_options.measurement_floor_translation = 0.002;
      options.filter_options.measurement_floor_rotation = degToRad(0.05);
    } else if (a == "--cells")
      options.target = MatchTarget::OccupiedCells;
    else if (a == "--crisp")
      options.occupancy.mode = OccupancyMode::Crisp;
    else if (a == "--odometry-floor") {
      const std::string v = next();
      std::sscanf(v.c_str(), "%lf,%lf", &options.filter_options.odometry_floor_translation,
                  &perturb_deg);
      options.filter_options.odometry_floor_rotation = degToRad(perturb_deg);
      perturb_deg = 0.0;
    } else if (a == "--no-pose-sigma")
      options.pose_sigma_of_map = false;
    else if (a == "--threshold")
      options.accuracy.occupied_threshold = std::atof(next().c_str());
    else if (a == "--spread")
      options.occupancy.spread_sigmas = std::atof(next().c_str());
    else if (a == "--tau")
      options.occupancy.tau = std::atof(next().c_str());
    else if (a == "--truth")
      use_truth = true;
    else if (a == "--no-octomap")
      octomap = false;
    else if (a == "--perturb")
      std::sscanf(next().c_str(), "%lf,%lf", &perturb_t, &perturb_deg);
    else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "bench_registration: unknown option '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  auto dataset = std::make_shared<Dataset>(loadDataset(argv[1]));
  if (use_truth) {
    for (std::size_t k = 0; k < dataset->stops.size(); ++k)
      dataset->stops[k].odometry =
          Pose::between(k == 0 ? Pose() : *dataset->stops[k - 1].truth, *dataset->stops[k].truth);
  }
  if (perturb_t > 0.0 || perturb_deg > 0.0)
    perturb(*dataset, perturb_t, perturb_deg);
  RegistrationSession session(dataset, options);
  std::printf(
      "stop  conv_ms match_ms fusion_ms integ_ms grad_ms target_ms step_ms eval_ms | octomap_ms | "
      "acc it fit "
      "inl | err_mm err_deg | ref_mm ref_deg | occupied f1\n");
  for (int k = 0; k < session.stepCount(); ++k) {
    session.runTo(k);
    const StepRecord& r = session.record(k);
    double octomap_ms = 0.0;
#ifdef PVGRID_HAVE_OCTOMAP
    if (octomap) {
      const Cloud world = session.worldCloud(k);
      octomap::Pointcloud hits;
      for (std::size_t i = 0; i < world.size(); ++i)
        if (world.kinds[i] == BeamKind::Hit)
          hits.push_back(world.points[i].x(), world.points[i].y(), world.points[i].z());
      const Eigen::Vector3f o = world.origins.empty() ? Eigen::Vector3f::Zero() : world.origins[0];
      octomap::OcTree tree(options.occupancy.resolution);
      const auto t0 = std::chrono::steady_clock::now();
      tree.insertPointCloud(hits, octomap::point3d(o.x(), o.y(), o.z()));
      octomap_ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
#else
    (void)octomap;
#endif
    std::printf(
        "%4d %8.1f %8.1f %9.2f %8.1f %7.1f %9.1f %7.1f %7.1f | %10.1f | %3d %3d %.4f %.3f | %6.1f "
        "%7.3f | "
        "%6.1f %7.3f | %zu %.4f P %.4f R %.4f\n",
        k, r.timings.conversion_ms, r.timings.matching_ms, r.timings.fusion_ms,
        r.timings.integration_ms, r.timings.gradient_ms, r.timings.target_ms, r.timings.step_ms,
        r.timings.evaluation_ms, octomap_ms, r.match.accepted ? 1 : 0, r.match.iterations,
        r.match.fitness, r.match.inlier_share,
        r.pose_error ? r.pose_error->translation_m * 1000 : -1.0,
        r.pose_error ? r.pose_error->rotation_deg : -1.0,
        r.reference_error ? r.reference_error->translation_m * 1000 : -1.0,
        r.reference_error ? r.reference_error->rotation_deg : -1.0, r.cells.occupied,
        r.accuracy ? r.accuracy->f1 : -1.0, r.accuracy ? r.accuracy->precision : -1.0,
        r.accuracy ? r.accuracy->recall : -1.0);
    if (r.pose_error) {
      const Pose truth = *dataset->stops[k].truth;
      const Vector6d e = localDifference(truth, r.posterior.mean);
      const Vector6d pe = localDifference(truth, r.prior.mean);
      const Vector6d me =
          r.measurement ? localDifference(truth, r.measurement->mean) : Vector6d::Zero();
      const Vector6d ps = r.prior.sigmas();
      std::printf(
          "     post err mm %.2f %.2f %.2f deg %.3f %.3f %.3f | prior err %.2f %.2f %.2f / %.3f "
          "%.3f %.3f (sig %.1f %.1f %.1f) | meas err %.2f %.2f %.2f / %.3f %.3f %.3f\n",
          e[0] * 1e3, e[1] * 1e3, e[2] * 1e3, radToDeg(e[3]), radToDeg(e[4]), radToDeg(e[5]),
          pe[0] * 1e3, pe[1] * 1e3, pe[2] * 1e3, radToDeg(pe[3]), radToDeg(pe[4]), radToDeg(pe[5]),
          ps[0] * 1e3, ps[1] * 1e3, ps[2] * 1e3, me[0] * 1e3, me[1] * 1e3, me[2] * 1e3,
          radToDeg(me[3]), radToDeg(me[4]), radToDeg(me[5]));
    }
    if (!r.match.reason.empty())
      std::printf("     match: %s\n", r.match.reason.c_str());
  }
  return 0;
}

}  // namespace
