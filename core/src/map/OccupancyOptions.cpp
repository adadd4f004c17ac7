#include "pvgrid/map/OccupancyOptions.h"

#include <cmath>
#include <sstream>
#include <string>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

void require(bool ok, const char* name, double value, const char* allowed) {
  if (!ok) {
    std::ostringstream text;  // shortest form: 1e-09, not 0.000000
    text << "occupancy option " << name << " = " << value
         << " is out of range (allowed: " << allowed << ")";
    throw InvalidArgument(text.str());
  }
}

bool isProbability(double p) {
  return std::isfinite(p) && p > 0.0 && p < 1.0;
}

}  // namespace

void OccupancyOptions::validate() const {
  require(std::isfinite(resolution) && resolution >= 0.01 && resolution <= 1.0, "resolution",
          resolution, "0.01 to 1 m");
  require(isProbability(prob_hit) && prob_hit > 0.5, "prob_hit", prob_hit, "0.5 < p < 1");
  require(isProbability(prob_miss) && prob_miss < 0.5, "prob_miss", prob_miss, "0 < p < 0.5");
  require(isProbability(clamp_min) && clamp_min < 0.5, "clamp_min", clamp_min, "0 < p < 0.5");
  require(isProbability(clamp_max) && clamp_max > 0.5, "clamp_max", clamp_max, "0.5 < p < 1");
  require(isProbability(occupancy_threshold), "occupancy_threshold", occupancy_threshold,
          "0 < p < 1");
  require(std::isfinite(tau) && tau > 0.0, "tau", tau, "> 0");
  require(max_range == -1.0 || (std::isfinite(max_range) && max_range > 0.0), "max_range",
          max_range, "-1 (unlimited) or > 0 m");
  require(std::isfinite(no_return_free_length) && no_return_free_length >= 0.0,
          "no_return_free_length", no_return_free_length, ">= 0 m");
  require(std::isfinite(sigma_pose) && sigma_pose >= 0.0, "sigma_pose", sigma_pose, ">= 0 m");
  require(std::isfinite(spread_sigmas) && spread_sigmas > 0.0 && spread_sigmas <= 10.0,
          "spread_sigmas", spread_sigmas, "0 < k <= 10");
  require(std::isfinite(free_stop_sigmas) && free_stop_sigmas >= 0.0, "free_stop_sigmas",
          free_stop_sigmas, ">= 0");
  require(threads >= 0 && threads <= 256, "threads", threads, "0 (all cores) to 256");
}

float logOddsOf(double probability) {
  return static_cast<float>(std::log(probability / (1.0 - probability)));
}

double probabilityOf(double log_odds, double tau) {
  return 1.0 / (1.0 + std::exp(-log_odds / tau));
}

}  // namespace pvgrid
