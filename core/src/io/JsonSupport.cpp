#include "JsonSupport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"

namespace pvgrid::io {
namespace {

/// nlohmann reports the last byte of the offending token: step back to its first byte.
std::size_t tokenStart(const std::string& text, std::size_t offset) {
  if (offset >= text.size())
    return offset;
  auto literal = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  };
  if (text[offset] == '"') {
    for (std::size_t i = offset; i-- > 0;) {
      if (text[i] == '\n')
        break;
      if (text[i] == '"' && (i == 0 || text[i - 1] != '\\'))
        return i;
    }
  } else if (literal(text[offset])) {
    while (offset > 0 && literal(text[offset - 1]))
      --offset;
  }
  return offset;
}

}  // namespace

nlohmann::json parseJson(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts the bytes read, the offending one included: convert it to line:column.
    std::size_t offset = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    offset = tokenStart(text, offset);
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    // Keep nlohmann's explanation, without its own "[json.exception...] parse error at ..:" part.
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos)
      reason = reason.substr(colon + 2);
    if (text.empty())
      reason = "an empty file";
    throw ParseError(path, line, offset - line_start + 1, "valid JSON", reason);
  } catch (const nlohmann::json::exception& e) {
    // Number overflow ("number overflow parsing '1e99999'"): locate the number in the text.
    std::string reason = e.what();
    const std::size_t bracket = reason.find("] ");
    if (bracket != std::string::npos)
      reason = reason.substr(bracket + 2);
    const std::size_t quote = reason.find('\'');
    const std::size_t end = quote == std::string::npos ? quote : reason.find('\'', quote + 1);
    std::size_t line = 0;
    std::size_t column = 0;
    if (end != std::string::npos) {
      const std::size_t at = text.find(reason.substr(quote + 1, end - quote - 1));
      if (at != std::string::npos) {
        line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
        const std::size_t newline = text.rfind('\n', at);
        column = newline == std::string::npos ? at + 1 : at - newline;
      }
    }
    throw ParseError(path, line, column, "valid JSON", reason);
  }
}

std::string describeJson(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array of " + std::to_string(value.size());
    case nlohmann::json::value_t::string: {
      std::string s = value.get<std::string>();
      if (s.size() > 30)
        s = s.substr(0, 30) + "...";
      return "the string \"" + s + "\"";
    }
    case nlohmann::json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    default:
      return "the number " + value.dump();
  }
}

void JsonReader::fail(const std::string& key, const std::string& expected,
                      const std::string& found) const {
  throw ParseError(path_, 0, 0, expected + " at '" + key + "'", found);
}

void JsonReader::requireObject(const nlohmann::json& value, const std::string& key,
                               std::initializer_list<const char*> allowed) const {
  if (!value.is_object())
    fail(key, "an object", describeJson(value));
  for (const auto& item : value.items()) {
    const bool known = item.key() == "comment" ||
                       std::any_of(allowed.begin(), allowed.end(),
                                   [&](const char* name) { return item.key() == name; });
    if (!known) {
      std::string names;
      for (const char* name : allowed)
        names += std::string(names.empty() ? "" : ", ") + name;
      fail(key.empty() ? std::string("(top level)") : key, "only the keys " + names,
           "unknown key \"" + item.key() + "\"");
    }
  }
}

const nlohmann::json* JsonReader::find(const nlohmann::json& object, const char* name) {
  const auto it = object.find(name);
  if (it == object.end() || it->is_null())
    return nullptr;
  return &*it;
}

const nlohmann::json& JsonReader::require(const nlohmann::json& object, const char* name,
                                          const std::string& key,
                                          const std::string& expected) const {
  const nlohmann::json* value = find(object, name);
  if (!value)
    fail(key, expected, "no such key");
  return *value;
}

double JsonReader::number(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_number())
    fail(key, "a number", describeJson(value));
  const double v = value.get<double>();
  if (!std::isfinite(v))
    fail(key, "a finite number", describeJson(value));
  return v;
}

long long JsonReader::integer(const nlohmann::json& value, const std::string& key,
                              long long minimum, long long maximum) const {
  if (!value.is_number_integer())
    fail(key, "a whole number", describeJson(value));
  const long long v =
      value.is_number_unsigned()
          ? static_cast<long long>(std::min<std::uint64_t>(value.get<std::uint64_t>(),
                                                           static_cast<std::uint64_t>(maximum) + 1))
          : value.get<long long>();
  if (v < minimum || v > maximum) {
    fail(key,
         "a whole number in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]",
         describeJson(value));
  }
  return v;
}

std::string JsonReader::string(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_string())
    fail(key, "a string", describeJson(value));
  return value.get<std::string>();
}

Eigen::VectorXd JsonReader::numbers(const nlohmann::json& value, const std::string& key,
                                    int size) const {
  if (!value.is_array() || value.size() != static_cast<std::size_t>(size)) {
    fail(key, "an array of " + std::to_string(size) + " numbers", describeJson(value));
  }
  Eigen::VectorXd out(size);
  for (int i = 0; i < size; ++i)
    out[i] = number(value[i], key + "[" + std::to_string(i) + "]");
  return out;
}

Eigen::Vector3d JsonReader::vector3(const nlohmann::json& value, const std::string& key) const {
  return numbers(value, key, 3);
}

Pose JsonReader::pose(const nlohmann::json& value, const std::string& key) const {
  if (!value.is_array() || value.size() != 6) {
    fail(key, "a pose [x, y, z, roll_deg, pitch_deg, yaw_deg]", describeJson(value));
  }
  const Eigen::VectorXd v = numbers(value, key, 6);
  return Pose::fromXyzRpy(v[0], v[1], v[2], degToRad(v[3]), degToRad(v[4]), degToRad(v[5]));
}

nlohmann::ordered_json poseToJson(const Pose& pose) {
  const Vector6d v = pose.toVector();
  return nlohmann::ordered_json::array(
      {v[0], v[1], v[2], radToDeg(v[3]), radToDeg(v[4]), radToDeg(v[5])});
}

nlohmann::ordered_json vectorToJson(const Eigen::Vector3d& v) {
  return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
}

}  // namespace pvgrid::io
