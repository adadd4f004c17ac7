#pragma once
/// \file Error.h
/// The exception hierarchy of pvgrid: every failure that crosses an API boundary is one of these.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace pvgrid {

/// Base of all pvgrid errors; `what()` is a complete, user-facing message.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file could not be opened, read, written or renamed.
class FileError : public Error {
 public:
  /// `action` is what failed ("open", "write", ...), `reason` why (may be empty).
  FileError(const std::string& path, const std::string& action, const std::string& reason = {});
  /// The file concerned.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Malformed content: names the file, the line (1-based, 0 if not line-oriented), the column or
/// field (1-based, 0 if unknown), what was expected and what was found.
class ParseError : public Error {
 public:
  /// Builds the message "FILE:LINE:COLUMN: expected EXPECTED, found FOUND".
  ParseError(const std::string& path, std::size_t line, std::size_t column,
             const std::string& expected, const std::string& found = {});
  /// The file concerned.
  const std::string& path() const { return path_; }
  /// 1-based line number, 0 when the format has no lines.
  std::size_t line() const { return line_; }
  /// 1-based column or field number, 0 when unknown.
  std::size_t column() const { return column_; }

 private:
  std::string path_;
  std::size_t line_ = 0;
  std::size_t column_ = 0;
};

/// A value given by a caller (option, flag, argument) is out of its allowed range.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// Long work was stopped through a Progress that reported cancellation.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace pvgrid
