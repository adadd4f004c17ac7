#pragma once
/// \file SessionArgs.h
/// The registration session's options on the command line, shared by the commands that run a
/// session (`build --filter`, `eval`, `render --filter`): the scan matcher's (MatcherArgs.h), the
/// odometry and measurement models of the pose filters and the matching range.

#include <vector>

#include "CommandLine.h"
#include "pvgrid/registration/RegistrationOptions.h"

namespace pvgrid::cli {

/// Applies the matcher options (applyMatcherArgs), --odometry-epsilon E, --odometry-floor M,DEG,
/// --measurement-floor M,DEG and --match-max-range M to `options`, then validates them; options
/// not given leave `options` unchanged. Throws InvalidArgument naming the option for a value out
/// of range.
void applySessionArgs(const ParsedArgs& args, RegistrationOptions& options);

/// Throws InvalidArgument naming the first session option given ("--method applies only with
/// --filter"): for commands that run a session only with --filter.
void refuseSessionArgs(const ParsedArgs& args);

/// The option table entries read by applySessionArgs (the matcher's included).
std::vector<OptionSpec> sessionOptionSpecs();

}  // namespace pvgrid::cli
