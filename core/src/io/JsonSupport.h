#pragma once
/// \file JsonSupport.h
/// Private helper of the JSON readers and writers (dataset.json, scene JSON): parsing with
/// line:column syntax errors, typed access that names the key path in every error, poses as
/// [x, y, z, roll_deg, pitch_deg, yaw_deg] arrays.

#include <initializer_list>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "pvgrid/pose/Pose.h"

namespace pvgrid::io {

/// Parses JSON text; syntax errors become ParseError(path, line, column, ...).
nlohmann::json parseJson(const std::string& text, const std::string& path);

/// Typed access to one JSON document, naming `path` and the key path in every error.
class JsonReader {
 public:
  /// `path` names the file in errors.
  explicit JsonReader(std::string path) : path_(std::move(path)) {}

  /// Throws ParseError("FILE: expected EXPECTED at 'KEY', found FOUND").
  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const std::string& found) const;
  /// Throws when `value` is not an object; then when it has a key outside `allowed`.
  void requireObject(const nlohmann::json& value, const std::string& key,
                     std::initializer_list<const char*> allowed) const;
  /// The member `name` of `object`, or nullptr (also for null values).
  static const nlohmann::json* find(const nlohmann::json& object, const char* name);
  /// The member `name`; throws when it is missing.
  const nlohmann::json& require(const nlohmann::json& object, const char* name,
                                const std::string& key, const std::string& expected) const;

  /// A finite number.
  double number(const nlohmann::json& value, const std::string& key) const;
  /// A whole number in [minimum, maximum].
  long long integer(const nlohmann::json& value, const std::string& key, long long minimum,
                    long long maximum) const;
  /// A string.
  std::string string(const nlohmann::json& value, const std::string& key) const;
  /// An array of `size` finite numbers.
  Eigen::VectorXd numbers(const nlohmann::json& value, const std::string& key, int size) const;
  /// An array of three numbers.
  Eigen::Vector3d vector3(const nlohmann::json& value, const std::string& key) const;
  /// [x, y, z, roll_deg, pitch_deg, yaw_deg] (metres, degrees).
  Pose pose(const nlohmann::json& value, const std::string& key) const;

  /// The file's path as given.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Describes a JSON value for an error message ("a string \"abc\"", "the number 3", ...).
std::string describeJson(const nlohmann::json& value);
/// A pose as [x, y, z, roll_deg, pitch_deg, yaw_deg].
nlohmann::ordered_json poseToJson(const Pose& pose);
/// A vector as [x, y, z].
nlohmann::ordered_json vectorToJson(const Eigen::Vector3d& v);

}  // namespace pvgrid::io
