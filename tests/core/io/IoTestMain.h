#pragma once
/// \file IoTestMain.h
/// test_core_io holds one QtTest class per format; each registers itself here and the shared
/// main runs them all.

#include <QObject>

#include <functional>
#include <memory>
#include <vector>

namespace pvgrid::test {

/// Makes one test object.
using SuiteFactory = std::function<std::unique_ptr<QObject>()>;

/// All registered suites, in registration order.
std::vector<SuiteFactory>& ioSuites();

/// Registers a suite at static initialisation.
struct RegisterSuite {
  /// Adds `factory` to ioSuites().
  explicit RegisterSuite(SuiteFactory factory) { ioSuites().push_back(std::move(factory)); }
};

}  // namespace pvgrid::test

/// Registers the QtTest class `Class` with test_core_io's main.
#define PVGRID_IO_SUITE(Class)                               \
  static const pvgrid::test::RegisterSuite register_##Class( \
      [] { return std::unique_ptr<QObject>(std::make_unique<Class>()); })
