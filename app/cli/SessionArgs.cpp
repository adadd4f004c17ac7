#include "SessionArgs.h"

#include <string>

#include "MatcherArgs.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"

namespace pvgrid::cli {
namespace {

/// "M,DEG" of `option` as metres and radians, both >= 0.
void parseFloorPair(const std::string& text, const std::string& option, double& metres,
                    double& radians) {
  const std::vector<double> v = parseNumberList(text, 2, "--" + option + " (metres,degrees)");
  if (!(v[0] >= 0.0) || !(v[1] >= 0.0))
    throw InvalidArgument("--" + option + ": expected metres,degrees, both >= 0");
  metres = v[0];
  radians = degToRad(v[1]);
}

}  // namespace

void applySessionArgs(const ParsedArgs& args, RegistrationOptions& options) {
  applyMatcherArgs(args, options.matcher);
  FilterOptions& filter = options.filter_options;
  if (const auto e = args.number("odometry-epsilon")) {
    if (!(*e >= 0.0))
      throw InvalidArgument("--odometry-epsilon: expected a number >= 0");
    filter.odometry_epsilon = *e;
  }
  if (const auto text = args.value("odometry-floor")) {
    parseFloorPair(*text, "odometry-floor", filter.odometry_floor_translation,
                   filter.odometry_floor_rotation);
  }
  if (const auto text = args.value("measurement-floor")) {
    parseFloorPair(*text, "measurement-floor", filter.measurement_floor_translation,
                   filter.measurement_floor_rotation);
  }
  if (const auto m = args.number("match-max-range")) {
    if (!(*m >= 0.0))
      throw InvalidArgument("--match-max-range: expected metres >= 0 (0 = every hit)");
    options.match_max_range = *m;
  }
  options.validate();
}

void refuseSessionArgs(const ParsedArgs& args) {
  for (const OptionSpec& o : sessionOptionSpecs()) {
    if (args.value(o.name))
      throw InvalidArgument("--" + o.name + " applies only with --filter");
  }
}

std::vector<OptionSpec> sessionOptionSpecs() {
  std::vector<OptionSpec> specs = matcherOptionSpecs();
  const RegistrationOptions defaults;
  const FilterOptions& f = defaults.filter_options;
  const auto text = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.')
      s.pop_back();
    return s;
  };
  specs.push_back({"odometry-epsilon", "E",
                   "odometry noise per unit of motion, sigma_U = E * |U_k| per component "
                   "(default " +
                       text(f.odometry_epsilon) + ")"});
  specs.push_back({"odometry-floor", "M,DEG",
                   "smallest odometry sigmas, metres and degrees (default " +
                       text(f.odometry_floor_translation) + "," +
                       text(radToDeg(f.odometry_floor_rotation)) + ")"});
  specs.push_back({"measurement-floor", "M,DEG",
                   "added in quadrature to the matcher's sigmas, metres and degrees (default " +
                       text(f.measurement_floor_translation) + "," +
                       text(radToDeg(f.measurement_floor_rotation)) + ")"});
  specs.push_back({"match-max-range", "M",
                   "match only hits within M metres of the sensor, 0 = all (default " +
                       text(defaults.match_max_range) + ")"});
  return specs;
}

}  // namespace pvgrid::cli
