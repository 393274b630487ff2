#pragma once
// Reading JSON data files with errors that name the file, the field and what
// was expected, e.g. "world.json: objects[2].mass: expected a positive number".

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace fetchworld {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, const std::string& field, const std::string& what)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + what) {}
};

// A view of one JSON value and where it came from. Cheap to copy.
class ConfigReader {
 public:
  // Parses a file; a syntax error names the file and byte position.
  static nlohmann::json loadFile(const std::string& path);
  static nlohmann::json parseText(const std::string& text, const std::string& source);
  // The text of a file; throws ConfigError when it cannot be read.
  // Larger input files are refused (a 10,000-object world is 1.8 MB).
  static constexpr std::size_t kMaxFileBytes = 16u << 20;
  static std::string readFile(const std::string& path);
  // Throws ConfigError naming `path` when it is a directory (which opens, and reads as nothing).
  static void requireFile(const std::string& path);
  // parseText, also requiring an object at the top level.
  static nlohmann::json parseObject(const std::string& text, const std::string& source);

  ConfigReader(const nlohmann::json& value, std::string file, std::string path = "");

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const nlohmann::json& json() const { return *value_; }
  bool has(const std::string& key) const;

  ConfigReader child(const std::string& key) const;  // required object
  std::optional<ConfigReader> optionalChild(const std::string& key) const;
  std::vector<ConfigReader> array(const std::string& key) const;  // required array
  std::vector<ConfigReader> optionalArray(const std::string& key) const;

  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  // A whole number in [low, high]: 2.5 or 1e30 where a count is meant is an error.
  std::int64_t whole(const std::string& key, std::int64_t low, std::int64_t high) const;
  std::int64_t whole(const std::string& key, std::int64_t fallback, std::int64_t low,
                     std::int64_t high) const;
  bool boolean(const std::string& key, bool fallback) const;
  Eigen::Vector3d vec3(const std::string& key) const;
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) const;
  // The value must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;

  // Rejects keys not in `known`, so that a typo does not pass silently.
  void allowOnly(const std::vector<std::string>& known) const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // "stages[0].setup.key": how errors name the field.
  std::string fieldName(const std::string& key) const;

 private:
  const nlohmann::json& at(const std::string& key) const;

  const nlohmann::json* value_;
  std::string file_;
  std::string path_;
};

}  // namespace fetchworld
