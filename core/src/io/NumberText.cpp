#include "pvgrid/io/NumberText.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "pvgrid/Error.h"

namespace pvgrid {

double parseDecimal(const std::string& text, const std::string& what) {
  // from_chars reads plain decimal only: no hexadecimal, no spaces, no "inf" or "nan".
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
    ++first;
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  if (text.empty() || end != last || error != std::errc() || !std::isfinite(value))
    throw InvalidArgument(what + ": expected a number, found '" + text + "'");
  return value;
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
