#include "CommandLine.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>

#include "pvgrid/Error.h"
#include "pvgrid/io/NumberText.h"

namespace pvgrid::cli {
namespace {

const OptionSpec* findOption(const Command& command, const std::string& name) {
  for (const OptionSpec& option : command.options) {
    if (option.name == name)
      return &option;
  }
  return nullptr;
}

}  // namespace

bool ParsedArgs::has(const std::string& name) const {
  return std::find(flags.begin(), flags.end(), name) != flags.end() || values.count(name) > 0;
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end())
    return std::nullopt;
  return it->second;
}

std::vector<std::string> ParsedArgs::valuesOf(const std::string& name) const {
  const auto it = all_values.find(name);
  return it == all_values.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> ParsedArgs::number(const std::string& name) const {
  const auto text = value(name);
  if (!text)
    return std::nullopt;
  return parseDecimal(*text, "--" + name);
}

long long parseWholeNumber(const std::string& text, const std::string& option) {
  // Plain digits are read exactly (a double would round seeds above 2^53).
  long long exact = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
    ++first;
  const auto [end, error] = std::from_chars(first, last, exact);
  if (!text.empty() && end == last && error == std::errc())
    return exact;
  if (end == last && error == std::errc::result_out_of_range)
    throw InvalidArgument(option + ": '" + text + "' is too large a whole number");
  throw InvalidArgument(option + ": expected a whole number, found '" + text + "'");
}

std::optional<long long> ParsedArgs::integer(const std::string& name) const {
  const auto text = value(name);
  if (!text)
    return std::nullopt;
  return parseWholeNumber(*text, "--" + name);
}

ParsedArgs parseArguments(const Command& command, const std::vector<std::string>& args) {
  ParsedArgs parsed;
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_done || arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      if (arg == "--") {
        options_done = true;
        continue;
      }
      if (!options_done && arg.size() > 1 && arg[0] == '-' && !std::isdigit(arg[1]) &&
          arg[1] != '.') {
        throw InvalidArgument("unknown option '" + arg + "' for 'pvgrid " + command.name +
                              "' (see pvgrid " + command.name + " --help)");
      }
      parsed.positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* option = findOption(command, name);
    if (!option) {
      throw InvalidArgument("unknown option '--" + name + "' for 'pvgrid " + command.name +
                            "' (see pvgrid " + command.name + " --help)");
    }
    if (option->value_name.empty()) {
      if (inline_value)
        throw InvalidArgument("option '--" + name + "' takes no value");
      if (std::find(parsed.flags.begin(), parsed.flags.end(), name) != parsed.flags.end())
        throw InvalidArgument("option '--" + name + "' is given twice; give it once");
      parsed.flags.push_back(name);
      continue;
    }
    std::string value;
    if (inline_value) {
      value = *inline_value;
    } else if (i + 1 < args.size()) {
      // "--out --json": the value is missing, not a folder named --json (--out=--json is one).
      const std::string& next = args[i + 1];
      if (next.size() > 2 && next.compare(0, 2, "--") == 0 &&
          findOption(command, next.substr(2, next.find('=') - 2)) != nullptr) {
        throw InvalidArgument("option '--" + name + "' needs a value " + option->value_name +
                              ", found the option '" + next + "' (--" + name + "=" + next +
                              " gives it that value)");
      }
      value = args[++i];
    } else {
      throw InvalidArgument("option '--" + name + "' needs a value " + option->value_name);
    }
    if (!option->repeatable && parsed.values.count(name)) {
      throw InvalidArgument("option '--" + name + "' is given twice ('" + parsed.values[name] +
                            "', '" + value + "'); give it once");
    }
    parsed.values[name] = value;
    parsed.all_values[name].push_back(value);
  }
  const int n = static_cast<int>(parsed.positional.size());
  if (n < command.min_positional || (command.max_positional >= 0 && n > command.max_positional)) {
    // The usage's leading words name the positionals ("SOURCE TARGET [--init T] ...").
    std::istringstream words(command.usage);
    std::string expected;
    for (std::string word; words >> word && word[0] != '-' && word[0] != '[';)
      expected += (expected.empty() ? "" : " ") + word;
    if (expected.empty())
      expected = "no arguments besides its options";
    std::string found = n == 0 ? "none" : "'" + parsed.positional.front() + "'";
    for (int k = 1; k < n; ++k)
      found += ", '" + parsed.positional[static_cast<std::size_t>(k)] + "'";
    throw InvalidArgument("pvgrid " + command.name + " takes " + expected + ", found " + found +
                          " (see pvgrid " + command.name + " --help)");
  }
  return parsed;
}

std::string commandHelp(const Command& command) {
  std::ostringstream out;
  out << "usage: pvgrid " << command.name << " " << command.usage << "\n\n"
      << command.summary << "\n";
  if (!command.description.empty())
    out << "\n" << command.description << "\n";
  if (!command.options.empty()) {
    out << "\noptions:\n";
    for (const OptionSpec& option : command.options) {
      std::string left = "  --" + option.name;
      if (!option.value_name.empty())
        left += " " + option.value_name;
      out << left;
      if (left.size() < 28) {
        out << std::string(28 - left.size(), ' ');
      } else {
        out << "\n" << std::string(28, ' ');
      }
      out << option.help << "\n";
    }
  }
  return out.str();
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace pvgrid::cli
