#include "PointCloudHeaders.h"

#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "TextLines.h"
#include "pvgrid/Error.h"

namespace pvgrid::io {
namespace {

/// Refuse headers that promise more than this many bytes of points (a damaged count).
constexpr unsigned long long kMaxDataBytes = 1ull << 34;

/// The header lines of a file (up to `end`), with line numbers, and the byte size after them.
class HeaderReader {
 public:
  explicit HeaderReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_)
      throw FileError(path, "open", "no such file or not readable");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<unsigned long long>(in_.tellg());
    in_.seekg(0);
  }
  /// The next header line split into words; false at the end of the file.
  bool next(std::vector<std::string>& words) {
    std::string line;
    if (!std::getline(in_, line))
      return false;
    ++line_;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    for (char c : line) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 0x20 && c != '\t') || u == 0x7f) {
        fail("a text header line", "binary bytes (damaged header?)");
      }
    }
    words.clear();
    std::istringstream split(line);
    for (std::string w; split >> w;)
      words.push_back(w);
    return true;
  }
  /// Bytes after the current position.
  unsigned long long remaining() {
    const auto pos = in_.tellg();
    return pos < 0 ? 0 : size_ - static_cast<unsigned long long>(pos);
  }
  /// Reads a little-endian 32-bit number after the header (binary_compressed sizes).
  bool readUint32(unsigned& value) {
    unsigned char b[4];
    if (!in_.read(reinterpret_cast<char*>(b), 4))
      return false;
    value = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<unsigned>(b[3]) << 24);
    return true;
  }
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw ParseError(path_, line_, 0, expected, found);
  }
  std::size_t line() const { return line_; }

 private:
  std::string path_;
  std::ifstream in_;
  unsigned long long size_ = 0;
  std::size_t line_ = 0;
};

unsigned long long wholeNumber(const HeaderReader& h, const std::string& word, const char* what) {
  const std::optional<double> v = parseNumber(word);
  if (!v || *v < 0 || *v != static_cast<double>(static_cast<unsigned long long>(*v)) || *v > 1e12) {
    h.fail(std::string("a whole number for ") + what, describeText(word));
  }
  return static_cast<unsigned long long>(*v);
}

std::size_t plyTypeSize(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

}  // namespace

void checkPcdHeader(const std::string& path) {
  HeaderReader h(path);
  std::vector<std::string> words;
  std::map<std::string, std::vector<std::string>> keys;
  std::string data;
  while (h.next(words)) {
    if (words.empty() || words[0][0] == '#')
      continue;
    const std::string& key = words[0];
    if (key != "VERSION" && key != "FIELDS" && key != "SIZE" && key != "TYPE" && key != "COUNT" &&
        key != "WIDTH" && key != "HEIGHT" && key != "VIEWPOINT" && key != "POINTS" &&
        key != "DATA") {
      h.fail(
          "a PCD header keyword (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, "
          "POINTS, DATA)",
          describeText(key));
    }
    keys[key] = std::vector<std::string>(words.begin() + 1, words.end());
    if (key == "DATA") {
      if (words.size() != 2)
        h.fail("DATA ascii, binary or binary_compressed", "another DATA line");
      data = words[1];
      break;
    }
  }
  if (data.empty())
    h.fail("a PCD header ending with a DATA line", "the end of the file");
  if (data != "ascii" && data != "binary" && data != "binary_compressed") {
    h.fail("DATA ascii, binary or binary_compressed", describeText(data));
  }
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH"}) {
    if (keys.count(required) == 0) {
      throw ParseError(path, 0, 0, std::string("a PCD header with a ") + required + " line",
                       "none");
    }
  }
  const auto& fields = keys["FIELDS"];
  if (fields.empty())
    throw ParseError(path, 0, 0, "at least one name in FIELDS", "none");
  std::vector<std::string> counts =
      keys.count("COUNT") ? keys["COUNT"] : std::vector<std::string>(fields.size(), "1");
  for (const char* key : {"SIZE", "TYPE", "COUNT"}) {
    const auto& values = std::string(key) == "COUNT" ? counts : keys[key];
    if (values.size() != fields.size()) {
      throw ParseError(path, 0, 0,
                       std::string("as many ") + key + " entries as FIELDS (" +
                           std::to_string(fields.size()) + ")",
                       std::to_string(values.size()));
    }
  }
  unsigned long long point_step = 0;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const unsigned long long size = wholeNumber(h, keys["SIZE"][i], "SIZE");
    const std::string& type = keys["TYPE"][i];
    const unsigned long long count = wholeNumber(h, counts[i], "COUNT");
    const bool ok_size = size == 1 || size == 2 || size == 4 || size == 8;
    if (!ok_size || (type != "I" && type != "U" && type != "F") || (type == "F" && size < 4) ||
        count == 0 || count > 100000) {
      throw ParseError(path, 0, 0, "a valid SIZE/TYPE/COUNT for field '" + fields[i] + "'",
                       "SIZE " + keys["SIZE"][i] + ", TYPE " + type + ", COUNT " + counts[i]);
    }
    point_step += size * count;
  }
  const unsigned long long width =
      wholeNumber(h, keys["WIDTH"].empty() ? "" : keys["WIDTH"][0], "WIDTH");
  const unsigned long long height =
      keys.count("HEIGHT")
          ? wholeNumber(h, keys["HEIGHT"].empty() ? "" : keys["HEIGHT"][0], "HEIGHT")
          : 1;
  const unsigned long long points = width * height;
  if (keys.count("POINTS") &&
      wholeNumber(h, keys["POINTS"].empty() ? "" : keys["POINTS"][0], "POINTS") != points) {
    throw ParseError(path, 0, 0, "POINTS = WIDTH x HEIGHT (" + std::to_string(points) + ")",
                     keys["POINTS"][0]);
  }
  if (points * point_step > kMaxDataBytes) {
    throw ParseError(path, 0, 0, "a plausible number of points", std::to_string(points));
  }
  if (data == "binary" && h.remaining() < points * point_step) {
    throw ParseError(
        path, 0, 0,
        std::to_string(points * point_step) + " bytes of binary points after the header",
        std::to_string(h.remaining()) + " bytes (truncated?)");
  }
  if (data == "ascii") {
    // PCL reads a word that is not a number as 0 without a word: check every value here.
    unsigned long long values_per_point = 0;
    for (std::size_t i = 0; i < fields.size(); ++i)
      values_per_point += wholeNumber(h, counts[i], "COUNT");
    std::vector<std::string> values;
    unsigned long long rows = 0;
    while (rows < points && h.next(values)) {
      if (values.empty())
        continue;
      if (values.size() != values_per_point) {
        h.fail(std::to_string(values_per_point) + " values per point (FIELDS with their COUNT)",
               std::to_string(values.size()));
      }
      for (const std::string& w : values) {
        if (!parseNumber(w) && w != "nan" && w != "NaN")
          h.fail("a number", describeText(w));
      }
      ++rows;
    }
    if (rows < points) {
      h.fail(std::to_string(points) + " points as the header says",
             std::to_string(rows) + " (truncated?)");
    }
    while (h.next(values)) {
      if (!values.empty()) {
        h.fail("the end of the file after the " + std::to_string(points) +
                   " points the header announces",
               "another row (a wrong WIDTH / POINTS?)");
      }
    }
  }
  if (data == "binary_compressed") {
    unsigned compressed = 0, uncompressed = 0;
    if (!h.readUint32(compressed) || !h.readUint32(uncompressed) || compressed > h.remaining() ||
        uncompressed != points * point_step) {
      throw ParseError(path, 0, 0, "consistent binary_compressed sizes", "damaged sizes");
    }
  }
}

void checkPlyHeader(const std::string& path) {
  HeaderReader h(path);
  std::vector<std::string> words;
  if (!h.next(words) || words.size() != 1 || words[0] != "ply") {
    h.fail("'ply' as the first line", words.empty() ? "something else" : describeText(words[0]));
  }
  std::string format;
  unsigned long long data_bytes = 0;
  bool fixed_size = true;
  bool ended = false;
  unsigned long long element_count = 0;
  bool in_element = false;
  // Each element's name, row count and properties (true: a list), for the ASCII rows.
  struct Element {
    std::string name;
    unsigned long long count = 0;
    std::vector<bool> lists;
  };
  std::vector<Element> elements;
  while (h.next(words)) {
    if (words.empty())
      continue;
    const std::string& key = words[0];
    if (key == "comment" || key == "obj_info")
      continue;
    if (key == "end_header") {
      ended = true;
      break;
    }
    if (key == "format") {
      if (words.size() != 3 || (words[1] != "ascii" && words[1] != "binary_little_endian" &&
                                words[1] != "binary_big_endian")) {
        h.fail("format ascii|binary_little_endian|binary_big_endian 1.0", "another format line");
      }
      format = words[1];
    } else if (key == "element") {
      if (words.size() != 3)
        h.fail("element NAME COUNT", "another element line");
      element_count = wholeNumber(h, words[2], "the element count");
      in_element = true;
      elements.push_back({words[1], element_count, {}});
    } else if (key == "property") {
      if (!in_element)
        h.fail("an element line before its properties", "a property");
      if (words.size() == 5 && words[1] == "list") {
        if (plyTypeSize(words[2]) == 0 || plyTypeSize(words[3]) == 0) {
          h.fail("a PLY list type", describeText(words[2] + " " + words[3]));
        }
        if (element_count > 0)
          fixed_size = false;
        elements.back().lists.push_back(true);
      } else if (words.size() == 3) {
        const std::size_t size = plyTypeSize(words[1]);
        if (size == 0)
          h.fail("a PLY property type (float, uchar, ...)", describeText(words[1]));
        data_bytes += size * element_count;
        elements.back().lists.push_back(false);
      } else {
        h.fail("property TYPE NAME or property list COUNT_TYPE ITEM_TYPE NAME", "another line");
      }
    } else {
      h.fail("a PLY header keyword (format, element, property, comment, end_header)",
             describeText(key));
    }
  }
  if (format.empty())
    throw ParseError(path, 0, 0, "a PLY format line", "none");
  if (!ended)
    h.fail("end_header", "the end of the file");
  if (data_bytes > kMaxDataBytes)
    throw ParseError(path, 0, 0, "a plausible PLY size", "too many elements");
  if (format != "ascii" && fixed_size && h.remaining() < data_bytes) {
    throw ParseError(path, h.line(), 0,
                     std::to_string(data_bytes) + " bytes of binary elements after end_header",
                     std::to_string(h.remaining()) + " bytes (truncated?)");
  }
  if (format == "ascii") {
    // PCL skips a word that is not a number and reads short or long rows without a word about
    // the line: every row is checked here, element by element, lists by their counts.
    for (const Element& element : elements) {
      for (unsigned long long row = 0; row < element.count; ++row) {
        if (!h.next(words)) {
          h.fail(std::to_string(element.count) + " " + element.name + " rows as the header says",
                 std::to_string(row) + " (truncated?)");
        }
        std::size_t at = 0;
        const auto value = [&](const char* what) {
          if (at >= words.size())
            h.fail(std::string("a ") + what + " of element '" + element.name + "'",
                   "the end of the row (too few values)");
          const std::string& w = words[at++];
          if (!parseNumber(w) && w != "nan" && w != "NaN")
            h.fail("a number", describeText(w));
          return w;
        };
        for (const bool list : element.lists) {
          if (!list) {
            value("value");
            continue;
          }
          const unsigned long long n = wholeNumber(h, value("list count"), "a list count");
          for (unsigned long long k = 0; k < n; ++k)
            value("list item");
        }
        if (at != words.size()) {
          h.fail(std::to_string(at) + " values in a row of element '" + element.name + "'",
                 std::to_string(words.size()));
        }
      }
    }
    while (h.next(words)) {
      if (!words.empty()) {
        h.fail("the end of the file after the elements the header announces",
               "another row (a wrong element count?)");
      }
    }
  }
}

}  // namespace pvgrid::io
