#include "MapTestMain.h"

#include <QtTest>

namespace pvgrid::test {

std::vector<MapSuiteFactory>& mapSuites() {
  static std::vector<MapSuiteFactory> suites;
  return suites;
}

}  // namespace pvgrid::test

int main(int argc, char** argv) {
  int failures = 0;
  for (const auto& make : pvgrid::test::mapSuites()) {
    const std::unique_ptr<QObject> suite = make();
    failures += QTest::qExec(suite.get(), argc, argv);
  }
  return failures == 0 ? 0 : 1;
}
