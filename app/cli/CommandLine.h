#pragma once
/// \file CommandLine.h
/// A small argument parser for pvgrid's subcommands: positionals, `--flag`, `--key VALUE` and
/// `--key=VALUE`, with generated help text.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pvgrid::cli {

/// One option a subcommand accepts.
struct OptionSpec {
  /// Name without the leading dashes ("json", "resolution").
  std::string name;
  /// Placeholder of the value ("R", "FILE"); empty for a flag without a value.
  std::string value_name;
  /// One line of help.
  std::string help;
};

/// The parsed command line of one subcommand.
class ParsedArgs {
 public:
  /// Positional arguments in order.
  std::vector<std::string> positional;
  /// Values of options that take one (last occurrence wins).
  std::map<std::string, std::string> values;
  /// Flags that were given.
  std::vector<std::string> flags;
  /// Every value of every option, in the order given (for options that may be repeated).
  std::map<std::string, std::vector<std::string>> all_values;

  /// True when flag `name` was given.
  bool has(const std::string& name) const;
  /// The value of option `name`, if given.
  std::optional<std::string> value(const std::string& name) const;
  /// All values of option `name` in order (empty when not given).
  std::vector<std::string> valuesOf(const std::string& name) const;
  /// The value of option `name` as a double; throws InvalidArgument naming the option.
  std::optional<double> number(const std::string& name) const;
  /// The value of option `name` as an integer; throws InvalidArgument naming the option.
  std::optional<long long> integer(const std::string& name) const;
};

/// A subcommand of `pvgrid`.
struct Command {
  /// Name as typed ("info").
  std::string name;
  /// One-line summary for `pvgrid --help`.
  std::string summary;
  /// Usage after "pvgrid NAME" ("INPUT [--json]").
  std::string usage;
  /// Longer description printed by `pvgrid NAME --help`.
  std::string description;
  /// Accepted options.
  std::vector<OptionSpec> options;
  /// Minimum and maximum number of positional arguments.
  int min_positional = 0;
  /// See min_positional; -1 means unbounded.
  int max_positional = -1;
  /// Runs the command; returns the exit status.
  std::function<int(const ParsedArgs&)> run;
};

/// Parses `args` (without the program and command names) against `command`'s options.
/// Throws InvalidArgument for unknown options, missing values or wrong positional counts.
ParsedArgs parseArguments(const Command& command, const std::vector<std::string>& args);

/// The help text of one command.
std::string commandHelp(const Command& command);

/// The extension of `path` in lower case, with its dot (".png"; empty when there is none).
std::string lowerExtension(const std::string& path);

/// The items of a comma-separated option value; throws InvalidArgument naming `what` when an
/// item is empty ("0.2,,0.3", a trailing comma) or there is none.
std::vector<std::string> splitCommaList(const std::string& text, const std::string& what);

/// Parses "A,B,C" into numbers; throws InvalidArgument naming `what` unless there are `count`.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what);

}  // namespace pvgrid::cli
