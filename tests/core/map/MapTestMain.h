#pragma once
/// \file MapTestMain.h
/// test_core_map holds one QtTest class per concern of the voxel grid; each registers itself
/// here and the shared main runs them all.

#include <QObject>

#include <functional>
#include <memory>
#include <vector>

namespace pvgrid::test {

/// Makes one test object.
using MapSuiteFactory = std::function<std::unique_ptr<QObject>()>;

/// All registered suites, in registration order.
std::vector<MapSuiteFactory>& mapSuites();

/// Registers a suite at static initialisation.
struct RegisterMapSuite {
  /// Adds `factory` to mapSuites().
  explicit RegisterMapSuite(MapSuiteFactory factory) { mapSuites().push_back(std::move(factory)); }
};

}  // namespace pvgrid::test

/// Registers the QtTest class `Class` with test_core_map's main.
#define PVGRID_MAP_SUITE(Class)                                 \
  static const pvgrid::test::RegisterMapSuite register_##Class( \
      [] { return std::unique_ptr<QObject>(std::make_unique<Class>()); })
