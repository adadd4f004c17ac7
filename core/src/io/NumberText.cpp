#include "pvgrid/io/NumberText.h"

#include <cmath>
#include <optional>

#include "TextLines.h"
#include "pvgrid/Error.h"

namespace pvgrid {

double parseDecimal(const std::string& text, const std::string& what) {
  // The data files' number reader (plain decimal, no hexadecimal or spaces), less what no
  // option may be: infinite, NaN, or too small to hold its digits (subnormal).
  const std::optional<double> value = io::parseNumber(text);
  if (!value || !std::isfinite(*value) || std::fpclassify(*value) == FP_SUBNORMAL)
    throw InvalidArgument(what + ": expected a number, found '" + text + "'");
  return *value;
}

std::vector<std::string> splitCommaList(const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (item.empty()) {
      throw InvalidArgument(
          what + ": expected a comma-separated list without empty items, found '" + text + "'");
    }
    items.push_back(item);
    if (comma == std::string::npos)
      return items;
    start = comma + 1;
  }
}

std::vector<double> parseNumberList(const std::string& text, std::size_t count,
                                    const std::string& what) {
  std::vector<double> numbers;
  for (const std::string& item : splitCommaList(text, what))
    numbers.push_back(parseDecimal(item, what));
  if (numbers.size() != count) {
    throw InvalidArgument(what + ": expected " + std::to_string(count) +
                          " comma-separated numbers, found '" + text + "'");
  }
  return numbers;
}

}  // namespace pvgrid
