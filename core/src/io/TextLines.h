#pragma once
/// \file TextLines.h
/// Private helper of the text readers: a whole text file walked line by line with 1-based line
/// numbers, field splitting with 1-based columns, and strict number parsing that reports
/// ParseError("FILE:LINE:COL: expected X, found Y").

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pvgrid::io {

/// One field of a line: its text without surrounding blanks and the 1-based column where it starts.
struct TextField {
  /// The field's text, trimmed of spaces, tabs and carriage returns.
  std::string_view text;
  /// 1-based byte column of the field's first character (of the separator gap when empty).
  std::size_t column = 1;
};

/// Splits `line` at every `separator` (empty fields are kept).
std::vector<TextField> splitFields(std::string_view line, char separator);
/// Splits `line` at runs of spaces and tabs (no empty fields).
std::vector<TextField> splitWhitespace(std::string_view line);
/// Parses a whole field as a number (decimal or exponent form, optional leading '+';
/// "nan", "inf" accepted); std::nullopt when it is anything else.
std::optional<double> parseNumber(std::string_view text);
/// Describes found text for an error message: 'abc' (shortened, bytes escaped), or "an empty
/// field".
std::string describeText(std::string_view text);
/// Trims spaces, tabs and carriage returns at both ends.
std::string_view trimBlanks(std::string_view text);

/// A text file read completely, walked line by line.
class TextLines {
 public:
  /// Reads `path`. Throws FileError when it cannot be read, and ParseError at the first NUL byte
  /// or other control character (binary garbage); tabs and carriage returns are allowed.
  explicit TextLines(std::string path);

  /// Moves to the next line; false at the end of the file.
  bool next();
  /// The current line without its line break.
  std::string_view line() const { return line_; }
  /// 1-based number of the current line (0 before the first next()).
  std::size_t lineNumber() const { return line_number_; }
  /// False when the current line is the last one and the file ends without a line break.
  bool lineTerminated() const { return terminated_; }
  /// True when the file holds nothing but blanks and line breaks.
  bool blank() const;
  /// The file's path as given.
  const std::string& path() const { return path_; }

  /// Throws ParseError at the current line.
  [[noreturn]] void fail(std::size_t column, const std::string& expected,
                         const std::string& found) const;
  /// Throws the error for an empty file ("FILE:1: expected X, found an empty file").
  [[noreturn]] void failEmpty(const std::string& expected) const;
  /// Throws the error for a line with the wrong number of fields; mentions truncation when the
  /// file ends without a line break in the middle of it.
  [[noreturn]] void failFieldCount(std::size_t expected, std::size_t found,
                                   const std::string& what) const;

  /// Parses `field` as a finite number; `what` names it in the error ("r12", "x").
  double finiteNumber(const TextField& field, const std::string& what) const;
  /// finiteNumber within float range (|v| <= FLT_MAX): coordinates stored as floats.
  double floatNumber(const TextField& field, const std::string& what) const;
  /// Parses `field` as a number that may be NaN or infinite.
  double anyNumber(const TextField& field, const std::string& what) const;

 private:
  std::string path_;
  std::string text_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
  std::string_view line_;
  bool terminated_ = true;
};

}  // namespace pvgrid::io
