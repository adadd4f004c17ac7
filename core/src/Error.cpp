#include "pvgrid/Error.h"

#include "pvgrid/Progress.h"
#include "pvgrid/Version.h"

namespace pvgrid {
namespace {

std::string fileMessage(const std::string& path, const std::string& action,
                        const std::string& reason) {
  std::string message = "cannot " + action + " '" + path + "'";
  if (!reason.empty())
    message += ": " + reason;
  return message;
}

std::string parseMessage(const std::string& path, std::size_t line, std::size_t column,
                         const std::string& expected, const std::string& found) {
  std::string message = path;
  if (line > 0)
    message += ":" + std::to_string(line);
  if (column > 0)
    message += ":" + std::to_string(column);
  message += ": expected " + expected;
  if (!found.empty())
    message += ", found " + found;
  return message;
}

}  // namespace

FileError::FileError(const std::string& path, const std::string& action, const std::string& reason)
    : Error(fileMessage(path, action, reason)), path_(path) {}

ParseError::ParseError(const std::string& path, std::size_t line, std::size_t column,
                       const std::string& expected, const std::string& found)
    : Error(parseMessage(path, line, column, expected, found)),
      path_(path),
      line_(line),
      column_(column) {}

Progress& nullProgress() {
  static Progress instance;
  return instance;
}

void throwIfCancelled(const Progress& progress) {
  if (progress.isCancelled())
    throw Cancelled();
}

const char* version() {
  return PVGRID_VERSION_STRING;
}

}  // namespace pvgrid
