/// \file AnalysisTestMain.cpp
/// Runs every test class of test_core_analysis (one QtTest executable per module).

#include <QtTest>

int runTestDenseVolume(int argc, char** argv);
int runTestGradient(int argc, char** argv);
int runTestPathPreview(int argc, char** argv);
int runTestSlice(int argc, char** argv);
int runTestSelection(int argc, char** argv);
int runTestMetrics(int argc, char** argv);

int main(int argc, char** argv) {
  int failures = 0;
  failures += runTestDenseVolume(argc, argv);
  failures += runTestGradient(argc, argv);
  failures += runTestPathPreview(argc, argv);
  failures += runTestSlice(argc, argv);
  failures += runTestSelection(argc, argv);
  failures += runTestMetrics(argc, argv);
  return failures;
}
