// Cell selections by probability and the cells CSV (Export.h).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/scene/Export.h"

namespace pvgrid {
namespace {

/// Parses a whole string as a probability in [0, 1]; false otherwise.
bool parseProbability(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+')
    ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && begin != end && value >= 0.0 && value <= 1.0;
}

/// Shortest text of a probability for messages ("0.5", "0.25").
std::string shortNumber(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Appends `value` with exactly 6 decimals, locale-independently.
void appendFixed6(std::string& line, double value) {
  char buffer[64];
  // -0.000000 would read badly: values that round to zero are written as 0.000000.
  if (std::abs(value) < 5e-7)
    value = 0.0;
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  line.append(buffer, result.ptr);
}

}  // namespace

ProbabilityRange parseCellThreshold(const std::string& text, const std::string& option) {
  if (text == "occupied")
    return ProbabilityRange{};
  const std::size_t colon = text.find(':');
  double p_min = 0.0;
  double p_max = 0.0;
  if (colon == std::string::npos || !parseProbability(text.substr(0, colon), p_min) ||
      !parseProbability(text.substr(colon + 1), p_max)) {
    throw InvalidArgument(option + " expects P_MIN:P_MAX with probabilities in [0, 1] (e.g. " +
                          "0.7:1) or 'occupied', found '" + text + "'");
  }
  if (p_min > p_max) {
    throw InvalidArgument(option + " " + text + ": P_MIN " + shortNumber(p_min) +
                          " is greater than P_MAX " + shortNumber(p_max));
  }
  ProbabilityRange range;
  range.min = p_min;
  range.max = p_max;
  range.min_exclusive = false;
  return range;
}

std::string describeRange(const ProbabilityRange& range) {
  return std::string("p in ") + (range.min_exclusive ? "(" : "[") + shortNumber(range.min) + ", " +
         shortNumber(range.max) + "]";
}

namespace {

/// Calls f(key) for every observed cell selectCells takes, in the grid's order.
template <class F>
void forEachSelectedCell(const VoxelGrid& grid, const ProbabilityRange& range,
                         std::optional<double> max_z, F&& f) {
  const double tau = grid.options().tau;
  const std::int32_t top = max_z ? highestCellAtOrBelow(*max_z, grid.resolution())
                                 : std::numeric_limits<std::int32_t>::max();
  grid.forEachCell([&](const VoxelKey& key, float log_odds) {
    if (key.z <= top && range.contains(probabilityOf(log_odds, tau)))
      f(key);
  });
}

}  // namespace

std::vector<VoxelKey> selectCells(const VoxelGrid& grid, const ProbabilityRange& range,
                                  std::optional<double> max_z) {
  std::vector<VoxelKey> keys;
  forEachSelectedCell(grid, range, max_z, [&](const VoxelKey& key) { keys.push_back(key); });
  std::sort(keys.begin(), keys.end());
  return keys;
}

bool anyCellSelected(const VoxelGrid& grid, const ProbabilityRange& range,
                     std::optional<double> max_z) {
  bool any = false;
  forEachSelectedCell(grid, range, max_z, [&](const VoxelKey&) { any = true; });
  return any;
}

void writeCellsCsv(const VoxelGrid& grid, const std::vector<VoxelKey>& cells,
                   const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) {
    std::string text = "x,y,z,p\n";
    text.reserve(std::min<std::size_t>(cells.size(), 1u << 20) * 40 + 16);
    for (std::size_t n = 0; n < cells.size(); ++n) {
      const Eigen::Vector3d c = grid.centerOf(cells[n]);
      appendFixed6(text, c.x());
      text += ',';
      appendFixed6(text, c.y());
      text += ',';
      appendFixed6(text, c.z());
      text += ',';
      appendFixed6(text, grid.probability(cells[n]));
      text += '\n';
      if (text.size() > (1u << 22)) {  // write in pieces of about 4 MB
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        text.clear();
      }
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
  });
}

}  // namespace pvgrid
