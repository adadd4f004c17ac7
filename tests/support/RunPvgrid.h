#pragma once
/// \file RunPvgrid.h
/// Runs the built `pvgrid` command line from a test. The test target defines
/// PVGRID_CLI_EXECUTABLE (see pvgrid_add_cli_test in tests/app/CMakeLists.txt).

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QVector>

namespace pvgrid::test {

/// What one run of `pvgrid` did.
struct CliRun {
  /// Exit status (-1 when it did not finish in time).
  int exit_code = -1;
  /// NormalExit unless it crashed (or did not finish).
  QProcess::ExitStatus exit_status = QProcess::CrashExit;
  /// Standard output.
  QString out;
  /// Standard error.
  QString err;
};

/// Runs `pvgrid ARGS...` with DISPLAY unset and waits up to `timeout_ms`.
inline CliRun runPvgrid(const QStringList& arguments, int timeout_ms = 600000) {
  QProcess process;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove("DISPLAY");
  process.setProcessEnvironment(env);
  process.start(QStringLiteral(PVGRID_CLI_EXECUTABLE), arguments);
  CliRun run;
  if (!process.waitForFinished(timeout_ms)) {
    process.kill();
    process.waitForFinished();
    return run;
  }
  run.exit_code = process.exitCode();
  run.exit_status = process.exitStatus();
  run.out = QString::fromUtf8(process.readAllStandardOutput());
  run.err = QString::fromUtf8(process.readAllStandardError());
  return run;
}

/// The JSON objects of a run's output, one per non-empty line (an invalid line gives an empty
/// object, which the caller's key checks then fail on).
inline QVector<QJsonObject> jsonLines(const QString& out) {
  QVector<QJsonObject> objects;
  for (const QString& line : out.split('\n', Qt::SkipEmptyParts)) {
    objects.push_back(QJsonDocument::fromJson(line.toUtf8()).object());
  }
  return objects;
}

}  // namespace pvgrid::test
