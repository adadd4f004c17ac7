#pragma once
/// \file CommandLine.h
/// A small argument parser for pvgrid's subcommands: positionals, `--flag`, `--key VALUE` and
/// `--key=VALUE`, with generated help text.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/io/NumberText.h"

namespace pvgrid::cli {

/// One option a subcommand accepts.
struct OptionSpec {
  /// Name without the leading dashes ("json", "resolution").
  std::string name;
  /// Placeholder of the value ("R", "FILE"); empty for a flag without a value.
  std::string value_name;
  /// One line of help.
  std::string help;
  /// True when the option may be given more than once (valuesOf() has every value); any other
  /// option given twice is refused, so that a script's mistake never passes silently.
  bool repeatable = false;
};

/// The parsed command line of one subcommand.
class ParsedArgs {
 public:
  /// Positional arguments in order.
  std::vector<std::string> positional;
  /// Values of options that take one (the last, for a repeatable option).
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
  /// The value of option `name` as a decimal number ("0.05", "-2", "1e-3"; not hexadecimal,
  /// infinite or NaN); throws InvalidArgument naming the option.
  std::optional<double> number(const std::string& name) const;
  /// The value of option `name` as a whole number, read exactly: digits with an optional sign
  /// ("12", "-3"; not "1.0", "1e3" or "0x1"); throws InvalidArgument naming the option.
  std::optional<long long> integer(const std::string& name) const;
};

/// `text` as a whole number, read exactly as ParsedArgs::integer reads an option's value;
/// throws InvalidArgument naming `option` ("--threads").
long long parseWholeNumber(const std::string& text, const std::string& option);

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
/// Throws InvalidArgument for unknown options, missing values, an option that is not repeatable
/// given twice, or wrong positional counts.
ParsedArgs parseArguments(const Command& command, const std::vector<std::string>& args);

/// The help text of one command.
std::string commandHelp(const Command& command);

/// The extension of `path` in lower case, with its dot (".png"; empty when there is none).
std::string lowerExtension(const std::string& path);

/// Option values are read with core's number parsing (pvgrid/io/NumberText.h).
using pvgrid::parseNumberList;
using pvgrid::splitCommaList;

}  // namespace pvgrid::cli
