#include "MatcherArgs.h"

namespace pvgrid::cli {

void applyMatcherArgs(const ParsedArgs& args, ScanMatcherOptions& matcher) {
  if (const auto method = args.value("method"))
    matcher.method = parseMatchMethod(*method);
  if (const auto solver = args.value("solver"))
    matcher.solver = parseMatchSolver(*solver);
}

std::vector<OptionSpec> matcherOptionSpecs() {
  return {
      {"method", "M", "scan matching cost: gicp (default), point-to-plane or point-to-point"},
      {"solver", "S", "gauss-newton (pvgrid's own iterations, default) or pcl (PCL's GICP / ICP)"}};
}

}  // namespace pvgrid::cli
