#include "SessionTestMain.h"

#include <QtTest>

namespace pvgrid::test {

std::vector<SessionSuiteFactory>& sessionSuites() {
  static std::vector<SessionSuiteFactory> suites;
  return suites;
}

}  // namespace pvgrid::test

int main(int argc, char** argv) {
  int failures = 0;
  for (const auto& make : pvgrid::test::sessionSuites()) {
    const std::unique_ptr<QObject> suite = make();
    failures += QTest::qExec(suite.get(), argc, argv);
  }
  return failures == 0 ? 0 : 1;
}
