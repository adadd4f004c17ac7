#pragma once
/// \file NumberText.h
/// Numbers and comma-separated lists typed by people (command-line options, `--slice`,
/// `--origin`): plain decimal only, read the same way wherever they are typed.

#include <cstddef>
#include <string>
#include <vector>

namespace pvgrid {

/// Reads `text` as a decimal number ("0.05", "-2", "+1e-3"): no hexadecimal, no spaces, not
/// infinite or NaN. Throws InvalidArgument "WHAT: expected a number, found 'TEXT'".
double parseDecimal(const std::string& text, const std::string& what);

/// The items of a comma-separated list; throws InvalidArgument naming `what` when an item is
/// empty ("0.2,,0.3", a trailing comma) or there is none.
std::vector<std::string> splitCommaList(const std::string& text, const std::string& what);

/// Parses "A,B,C" into exactly `count` decimal numbers; throws InvalidArgument naming `what`.
std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what);

}  // namespace pvgrid
