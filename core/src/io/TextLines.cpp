#include "TextLines.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>

#include "FileBytes.h"
#include "pvgrid/Error.h"

namespace pvgrid::io {
namespace {

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

/// True for bytes that never occur in a text file: NUL and the C0 controls except tab, LF, CR
/// (form feed and vertical tab included), and DEL.
bool isBinaryByte(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f;
}

}  // namespace

std::string_view trimBlanks(std::string_view text) {
  while (!text.empty() && isBlank(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && isBlank(text.back()))
    text.remove_suffix(1);
  return text;
}

std::vector<TextField> splitFields(std::string_view line, char separator) {
  std::vector<TextField> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    const std::string_view raw =
        line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    std::size_t lead = 0;
    while (lead < raw.size() && isBlank(raw[lead]))
      ++lead;
    fields.push_back({trimBlanks(raw), start + lead + 1});
    if (end == std::string_view::npos)
      break;
    start = end + 1;
  }
  return fields;
}

std::vector<TextField> splitWhitespace(std::string_view line) {
  std::vector<TextField> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i]))
      ++i;
    if (i >= line.size())
      break;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(line[i]))
      ++i;
    fields.push_back({line.substr(start, i - start), start + 1});
  }
  return fields;
}

std::optional<double> parseNumber(std::string_view text) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+'))
      return std::nullopt;
  }
  if (text.empty())
    return std::nullopt;
  double value = 0.0;
  const auto result =
      std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range) {
    // Denormal or huge: fall back on strtod's rounding (inf or 0), only for well-formed text.
    if (result.ptr != text.data() + text.size())
      return std::nullopt;
    return std::strtod(std::string(text).c_str(), nullptr);
  }
  if (result.ec != std::errc() || result.ptr != text.data() + text.size())
    return std::nullopt;
  return value;
}

std::string describeText(std::string_view text) {
  if (text.empty())
    return "an empty field";
  constexpr std::size_t kMaxShown = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMaxShown)
    out += "...";
  return out + "'";
}

TextLines::TextLines(std::string path) : path_(std::move(path)), text_(readFileBytes(path_)) {
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text_.size(); ++i) {
    const auto c = static_cast<unsigned char>(text_[i]);
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    } else if (isBinaryByte(c)) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw ParseError(path_, line, i - line_start + 1, "text",
                       std::string("binary byte ") + hex + " (not a text file)");
    }
  }
  // A UTF-8 byte order mark is not part of the first line.
  if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0)
    position_ = 3;
}

bool TextLines::next() {
  if (position_ >= text_.size())
    return false;
  const std::size_t end = text_.find('\n', position_);
  std::string_view view(text_);
  if (end == std::string::npos) {
    line_ = view.substr(position_);
    position_ = text_.size();
    terminated_ = false;
  } else {
    line_ = view.substr(position_, end - position_);
    position_ = end + 1;
    terminated_ = true;
  }
  if (!line_.empty() && line_.back() == '\r')
    line_.remove_suffix(1);
  ++line_number_;
  return true;
}

bool TextLines::blank() const {
  for (char c : text_) {
    if (!isBlank(c) && c != '\n')
      return false;
  }
  return true;
}

void TextLines::fail(std::size_t column, const std::string& expected,
                     const std::string& found) const {
  throw ParseError(path_, line_number_, column, expected, found);
}

void TextLines::failEmpty(const std::string& expected) const {
  throw ParseError(path_, 1, 0, expected, text_.empty() ? "an empty file" : "a blank file");
}

void TextLines::failFieldCount(std::size_t expected, std::size_t found,
                               const std::string& what) const {
  std::string message = std::to_string(found) + (found == 1 ? " field" : " fields");
  if (!terminated_ && found < expected) {
    message += " (the file ends in the middle of this line: truncated?)";
  }
  fail(0, std::to_string(expected) + " fields (" + what + ")", message);
}

double TextLines::anyNumber(const TextField& field, const std::string& what) const {
  const std::optional<double> value = parseNumber(field.text);
  if (!value)
    fail(field.column, "a number for " + what, describeText(field.text));
  return *value;
}

double TextLines::finiteNumber(const TextField& field, const std::string& what) const {
  const double value = anyNumber(field, what);
  if (!std::isfinite(value))
    fail(field.column, "a finite number for " + what, describeText(field.text));
  return value;
}

double TextLines::floatNumber(const TextField& field, const std::string& what) const {
  const double value = finiteNumber(field, what);
  if (std::abs(value) > double(std::numeric_limits<float>::max()))
    fail(field.column, "a number within float range (+-3.4e38) for " + what,
         describeText(field.text));
  return value;
}

}  // namespace pvgrid::io
