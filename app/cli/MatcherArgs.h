#pragma once
/// \file MatcherArgs.h
/// The scan matcher's options on the command line, shared by `pvgrid register` and the commands
/// that run a registration session (`build --filter`, `eval`, `render --filter`).

#include <vector>

#include "CommandLine.h"
#include "pvgrid/registration/ScanMatcher.h"

namespace pvgrid::cli {

/// Applies --method (gicp, point-to-plane, point-to-point) and --solver (gauss-newton, pcl) to
/// `matcher`; options not given leave it unchanged. Throws InvalidArgument for other names.
void applyMatcherArgs(const ParsedArgs& args, ScanMatcherOptions& matcher);

/// The option table entries read by applyMatcherArgs.
std::vector<OptionSpec> matcherOptionSpecs();

}  // namespace pvgrid::cli
