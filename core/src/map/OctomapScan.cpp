/// \file OctomapScan.cpp
/// Validation of OctoMap files: the header as AbstractOcTree::readHeader parses it, then every
/// node of the data with bounds and depth checks, counting nodes and expanded cells.

#include "OctomapScan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "pvgrid/Error.h"

namespace pvgrid::detail {
namespace {

const std::string kFullHeader = "# Octomap OcTree file";
const std::string kBinaryHeader = "# Octomap OcTree binary file";

/// Cells at full depth of one leaf at `depth`: 8^(16 - depth).
std::uint64_t cellsOfLeaf(int depth) {
  return std::uint64_t(1) << (3 * (kOctomapDepth - depth));
}

std::string printable(const std::string& line) {
  std::string s;
  for (char c : line.substr(0, 40))
    s += (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F) ? c : '?';
  return "'" + s + (line.size() > 40 ? "...'" : "'");
}

void skipLine(std::istream& s) {
  char c;
  do {
    c = static_cast<char>(s.get());
  } while (s.good() && c != '\n');
}

class Scanner {
 public:
  Scanner(const std::string& path, const std::string& data, std::uint64_t max_cells)
      : path_(path), data_(data), max_cells_(max_cells) {}

  OctomapFileInfo scan() {
    const std::size_t data_start = readHeader();
    pos_ = data_start;
    if (info_.nodes == 0 && data_start < data_.size()) {
      fail("the end of the file after 'size 0' (an empty tree)",
           std::to_string(data_.size() - data_start) + " more bytes (damaged header?)");
    }
    if (info_.nodes > 0) {
      if (info_.binary) {
        if (scanBinaryNode(0) == 0)
          addLeaf(0);  // liboctomap makes a root without children an occupied leaf
      } else {
        scanFullNode(0);
      }
      if (counted_nodes_ != info_.nodes) {
        fail(std::to_string(info_.nodes) + " nodes as the header says",
             std::to_string(counted_nodes_) + " (damaged)");
      }
    }
    return info_;
  }

 private:
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw ParseError(path_, 0, 0, expected, found);
  }

  /// As fail, naming the header line the stream `s` stands on.
  [[noreturn]] void failInHeader(std::istream& s, const std::string& expected,
                                 const std::string& found) const {
    s.clear();
    const std::streamoff at = s.tellg();
    const std::size_t end = at < 0 ? data_.size() : static_cast<std::size_t>(at);
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(data_.begin(), data_.begin() + end, '\n'));
    throw ParseError(path_, line, 0, expected, found);
  }

  void need(std::size_t bytes, int depth) const {
    if (pos_ + bytes > data_.size()) {
      fail(std::to_string(pos_ + bytes - data_.size()) + " more bytes of node " +
               std::to_string(counted_nodes_ + 1) + " (depth " + std::to_string(depth) + ")",
           "the end of the file: truncated at byte " + std::to_string(data_.size()));
    }
  }

  /// Parses the text header exactly as liboctomap does; returns where the data starts.
  std::size_t readHeader() {
    std::istringstream s(data_);
    std::string line;
    std::getline(s, line);
    if (line.compare(0, kBinaryHeader.size(), kBinaryHeader) == 0) {
      info_.binary = true;
    } else if (line.compare(0, kFullHeader.size(), kFullHeader) == 0) {
      info_.binary = false;
    } else {
      fail("'" + kFullHeader + "' header (or '" + kBinaryHeader + "')",
           (data_.empty() ? std::string("an empty file") : printable(line)) +
               ": not an OctoMap file");
    }
    std::string id;
    unsigned size = 0;
    double res = 0.0;
    bool header_read = false;
    std::string token;
    while (s.good() && !header_read) {
      s >> token;
      if (token == "data") {
        header_read = true;
        skipLine(s);
      } else if (token.compare(0, 1, "#") == 0) {
        skipLine(s);
      } else if (token == "id") {
        s >> id;
        if (id == "1")
          id = "OcTree";  // liboctomap's deprecated id
        if (id != "OcTree") {
          failInHeader(s,
                       std::string("tree type OcTree (the only ") + (info_.binary ? ".bt" : ".ot") +
                           " type pvgrid reads, as liboctomap's OcTree)",
                       "'" + id + "'");
        }
      } else if (token == "res" || token == "size") {
        std::string value;
        s >> value;
        std::istringstream number(value);
        if (token == "res")
          number >> res;
        else
          number >> size;
        if (number.fail() || !number.eof() || (token == "size" && value.front() == '-')) {
          failInHeader(s,
                       std::string(token == "res" ? "a resolution in metres" : "a node count") +
                           " after '" + token + "'",
                       printable(value));
        }
      } else {
        skipLine(s);
      }
    }
    if (!header_read)
      fail("a header ending in a 'data' line", "the end of the file");
    if (id.empty())
      fail("an 'id' line in the header", "none");
    if (!(std::isfinite(res) && res >= 0.01 && res <= 1.0)) {
      std::ostringstream found;
      found << res << " m";
      fail("a resolution of 0.01 to 1 m (pvgrid's range)", found.str());
    }
    info_.id = id;
    info_.resolution = res;
    info_.nodes = size;
    const std::streamoff at = s.tellg();
    return at < 0 ? data_.size() : static_cast<std::size_t>(at);
  }

  void addLeaf(int depth) {
    ++info_.leaves;
    info_.cells += cellsOfLeaf(depth);
    if (info_.cells > max_cells_) {
      fail("at most " + std::to_string(max_cells_) +
               " cells at full depth (OctomapReadOptions::max_cells)",
           "leaves expanding to more (a pruned leaf at depth " + std::to_string(depth) +
               " alone is " + std::to_string(cellsOfLeaf(depth)) + " cells)");
    }
  }

  /// One node of a .bt (2 bytes: 2 bits per child); returns its number of children.
  int scanBinaryNode(int depth) {
    need(2, depth);
    ++counted_nodes_;
    const unsigned bits = static_cast<unsigned char>(data_[pos_]) |
                          (unsigned(static_cast<unsigned char>(data_[pos_ + 1])) << 8);
    pos_ += 2;
    int children = 0;
    int inner_count = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned code = (bits >> (2 * i)) & 3u;  // 1 free leaf, 2 occupied leaf, 3 inner
      if (code == 0)
        continue;
      ++children;
      if (code == 3) {
        if (depth + 1 >= kOctomapDepth)
          fail("leaves at depth 16 at most", "an inner node below it (damaged)");
        ++inner_count;
      } else {
        ++counted_nodes_;
        addLeaf(depth + 1);
      }
    }
    // The inner children follow in child order, each counting itself.
    for (int k = 0; k < inner_count; ++k) {
      if (scanBinaryNode(depth + 1) == 0)
        fail("an inner node with children", "one without any (damaged)");
    }
    return children;
  }

  /// One node of an .ot: float log-odds, then a byte with one bit per existing child.
  void scanFullNode(int depth) {
    need(sizeof(float) + 1, depth);
    ++counted_nodes_;
    float value;
    std::memcpy(&value, data_.data() + pos_, sizeof value);
    const auto children = static_cast<unsigned char>(data_[pos_ + sizeof(float)]);
    pos_ += sizeof(float) + 1;
    if (children == 0) {
      if (!std::isfinite(value))
        fail("finite leaf log-odds", std::to_string(value) + " (damaged)");
      if (info_.leaves == 0) {
        info_.min_leaf_log_odds = info_.max_leaf_log_odds = value;
      } else {
        info_.min_leaf_log_odds = std::min(info_.min_leaf_log_odds, value);
        info_.max_leaf_log_odds = std::max(info_.max_leaf_log_odds, value);
      }
      addLeaf(depth);
      return;
    }
    if (depth >= kOctomapDepth)
      fail("leaves at depth 16 at most", "a node with children there (damaged)");
    for (int i = 0; i < 8; ++i) {
      if (children & (1u << i))
        scanFullNode(depth + 1);
    }
  }

  const std::string& path_;
  const std::string& data_;
  std::uint64_t max_cells_;
  std::size_t pos_ = 0;
  std::uint64_t counted_nodes_ = 0;
  OctomapFileInfo info_;
};

}  // namespace

OctomapFileInfo scanOctomapFile(const std::string& path, const std::string& data,
                                std::uint64_t max_cells) {
  return Scanner(path, data, max_cells).scan();
}

}  // namespace pvgrid::detail
