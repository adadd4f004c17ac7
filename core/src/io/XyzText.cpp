#include "XyzText.h"

#include <algorithm>
#include <cctype>
#include <optional>

#include "TextFormat.h"
#include "TextLines.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid::io {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

/// Which columns hold x, y, z and the intensity.
struct XyzLayout {
  char separator = ' ';
  std::size_t columns = 0;
  std::size_t x = 0, y = 1, z = 2;
  std::optional<std::size_t> intensity;
};

std::vector<TextField> split(std::string_view line, char separator) {
  return separator == ',' ? splitFields(line, ',') : splitWhitespace(line);
}

/// A header row names the columns; x, y, z must be among them (else the first three are used).
void applyHeader(const std::vector<TextField>& fields, XyzLayout& layout) {
  std::optional<std::size_t> x, y, z;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name = lowercase(fields[i].text);
    if (name == "x" || name == "//x")
      x = i;
    if (name == "y")
      y = i;
    if (name == "z")
      z = i;
    if (name == "intensity" || name == "i" || name == "reflectance" || name == "scalar_intensity") {
      layout.intensity = i;
    }
  }
  if (x && y && z) {
    layout.x = *x;
    layout.y = *y;
    layout.z = *z;
  }
}

}  // namespace

Cloud readXyzText(const std::string& path, const Eigen::Vector3f& origin) {
  TextLines lines(path);
  if (lines.blank())
    lines.failEmpty("points 'x y z' per line");
  XyzLayout layout;
  std::vector<TextField> header;
  bool first = true;
  Cloud cloud;
  while (lines.next()) {
    const std::string_view text = trimBlanks(lines.line());
    if (text.empty() || text.front() == '#')
      continue;
    if (first) {
      first = false;
      layout.separator = text.find(',') != std::string_view::npos ? ',' : ' ';
      std::vector<TextField> fields = split(text, layout.separator);
      if (!parseNumber(fields.front().text)) {  // one header line of column names
        header = std::move(fields);
        continue;
      }
    }
    const std::vector<TextField> fields = split(lines.line(), layout.separator);
    if (layout.columns == 0) {
      layout.columns = fields.size();
      if (layout.columns < 3)
        lines.failFieldCount(3, fields.size(), "x, y, z");
      if (!header.empty()) {
        if (header.size() != layout.columns) {
          lines.fail(0, std::to_string(header.size()) + " fields as the header row names",
                     std::to_string(fields.size()) + " fields");
        }
        applyHeader(header, layout);
      } else if (layout.columns == 4) {
        layout.intensity = 3;  // x y z intensity
      }
    }
    if (fields.size() != layout.columns) {
      lines.failFieldCount(layout.columns, fields.size(), "the same number as the first point");
    }
    const Eigen::Vector3f p(static_cast<float>(lines.floatNumber(fields[layout.x], "x")),
                            static_cast<float>(lines.floatNumber(fields[layout.y], "y")),
                            static_cast<float>(lines.floatNumber(fields[layout.z], "z")));
    if (layout.intensity) {
      const auto value = lines.floatNumber(fields[*layout.intensity], "intensity");
      cloud.add(p, origin, BeamKind::Hit, static_cast<float>(value), true);
    } else {
      cloud.add(p, origin, BeamKind::Hit);
    }
  }
  if (cloud.empty()) {
    throw ParseError(path, lines.lineNumber() + 1, 0, "at least one point 'x y z'",
                     "the end of the file");
  }
  return cloud;
}

void writeXyzText(const std::string& path, const Cloud& cloud, bool csv) {
  const bool intensity = cloud.intensities.size() == cloud.size() && !cloud.empty();
  const char separator = csv ? ',' : ' ';
  std::string text;
  if (csv)
    text = intensity ? "x,y,z,intensity\n" : "x,y,z\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] != BeamKind::Hit)
      continue;
    const Eigen::Vector3f& p = cloud.points[i];
    appendShortest(text, p.x());
    text += separator;
    appendShortest(text, p.y());
    text += separator;
    appendShortest(text, p.z());
    if (intensity) {
      text += separator;
      appendShortest(text, cloud.intensities[i]);
    }
    text += '\n';
  }
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(text.data(), text.size()); }, true);
}

}  // namespace pvgrid::io
