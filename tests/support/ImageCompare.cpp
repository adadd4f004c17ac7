// pvgrid_image_compare ACTUAL BASELINE [--threshold T] [--max-share S] [--max-mean M]
//                      [--diff DIFF.png]
// Compares a rendered image with its committed baseline. A pixel "differs" when its largest
// channel difference exceeds T (default 16 of 255). The images match when the share of
// differing pixels is at most S (default 0.005) and the mean absolute channel error at most M
// (default 2.0). On a mismatch a difference image is written: differing pixels red, the rest a
// faded grey copy of the baseline. Exit status 0 match, 1 mismatch, 2 unreadable input.

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

#include "pvgrid/scene/Image.h"

namespace {

struct Options {
  std::string actual;
  std::string baseline;
  std::string diff;
  int threshold = 16;
  double max_share = 0.005;
  double max_mean = 2.0;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc)
        throw std::runtime_error("missing value after " + a);
      return argv[++i];
    };
    if (a == "--threshold") {
      o.threshold = std::stoi(next());
    } else if (a == "--max-share") {
      o.max_share = std::stod(next());
    } else if (a == "--max-mean") {
      o.max_mean = std::stod(next());
    } else if (a == "--diff") {
      o.diff = next();
    } else if (o.actual.empty()) {
      o.actual = a;
    } else if (o.baseline.empty()) {
      o.baseline = a;
    } else {
      throw std::runtime_error("unexpected argument " + a);
    }
  }
  if (o.baseline.empty())
    throw std::runtime_error("usage: ACTUAL BASELINE [options]");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  pvgrid::RgbImage actual;
  pvgrid::RgbImage baseline;
  try {
    o = parse(argc, argv);
    actual = pvgrid::readPng(o.actual);
    baseline = pvgrid::readPng(o.baseline);
  } catch (const std::exception& e) {
    std::cerr << "pvgrid_image_compare: " << e.what() << "\n";
    return 2;
  }
  if (actual.width != baseline.width || actual.height != baseline.height) {
    std::cerr << "size differs: " << actual.width << "x" << actual.height << " vs baseline "
              << baseline.width << "x" << baseline.height << "\n";
    return 1;
  }
  const std::size_t pixels = static_cast<std::size_t>(actual.width) * actual.height;
  std::size_t differing = 0;
  double sum_abs = 0.0;
  pvgrid::RgbImage diff = baseline;
  for (std::size_t i = 0; i < pixels; ++i) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(actual.pixels[3 * i + c]) - int(baseline.pixels[3 * i + c]));
      largest = std::max(largest, d);
      sum_abs += d;
    }
    const bool differs = largest > o.threshold;
    if (differs)
      ++differing;
    const int grey =
        (baseline.pixels[3 * i] + baseline.pixels[3 * i + 1] + baseline.pixels[3 * i + 2]) / 3;
    const auto faded = static_cast<std::uint8_t>(192 + grey / 4);
    diff.pixels[3 * i] = differs ? 255 : faded;
    diff.pixels[3 * i + 1] = differs ? 0 : faded;
    diff.pixels[3 * i + 2] = differs ? 0 : faded;
  }
  const double share = static_cast<double>(differing) / static_cast<double>(pixels);
  const double mean = sum_abs / (3.0 * static_cast<double>(pixels));
  const bool match = share <= o.max_share && mean <= o.max_mean;
  std::cout << (match ? "match" : "MISMATCH") << ": " << differing << " of " << pixels
            << " pixels differ by more than " << o.threshold << " (share " << share << ", allowed "
            << o.max_share << "), mean abs error " << mean << " (allowed " << o.max_mean << ")\n";
  if (!match && !o.diff.empty()) {
    try {
      pvgrid::writePng(diff, o.diff);
      std::cout << "difference image: " << o.diff << "\n";
    } catch (const std::exception& e) {
      std::cerr << "pvgrid_image_compare: " << e.what() << "\n";
    }
  }
  return match ? 0 : 1;
}
