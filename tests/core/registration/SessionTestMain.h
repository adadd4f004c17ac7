#pragma once
/// \file SessionTestMain.h
/// test_core_session holds one QtTest class per concern (sample data, real scans); each
/// registers itself here and the shared main runs them all.

#include <QObject>

#include <functional>
#include <memory>
#include <vector>

namespace pvgrid::test {

/// Makes one test object.
using SessionSuiteFactory = std::function<std::unique_ptr<QObject>()>;

/// All registered suites, in registration order.
std::vector<SessionSuiteFactory>& sessionSuites();

/// Registers a suite at static initialisation.
struct RegisterSessionSuite {
  /// Adds `factory` to sessionSuites().
  explicit RegisterSessionSuite(SessionSuiteFactory factory) {
    sessionSuites().push_back(std::move(factory));
  }
};

}  // namespace pvgrid::test

/// Registers the QtTest class `Class` with test_core_session's main.
#define PVGRID_SESSION_SUITE(Class)                                 \
  static const pvgrid::test::RegisterSessionSuite register_##Class( \
      [] { return std::unique_ptr<QObject>(std::make_unique<Class>()); })
