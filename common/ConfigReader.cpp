#include "common/ConfigReader.h"

#include <filesystem>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace fetchworld {

void ConfigReader::requireFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw ConfigError(path, "", "is a directory, not a file");
  }
}

std::string ConfigReader::readFile(const std::string& path) {
  requireFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open the file");
  // Read a part at a time up to the bound: /dev/zero, or a world of a million
  // objects (178 MB, 1.5 GB parsed), is refused at once, not read whole.
  std::string text;
  std::array<char, 1 << 16> part{};
  while (in.read(part.data(), part.size()) || in.gcount() > 0) {
    text.append(part.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) {
      throw ConfigError(path, "",
                        "is larger than " + std::to_string(kMaxFileBytes >> 20) +
                            " MiB: no configuration, world or curriculum is that large");
    }
  }
  return text;
}

nlohmann::json ConfigReader::loadFile(const std::string& path) {
  return parseText(readFile(path), path);
}

nlohmann::json ConfigReader::parseObject(const std::string& text, const std::string& source) {
  nlohmann::json doc = parseText(text, source);
  if (!doc.is_object()) throw ConfigError(source, "", "expected a JSON object at the top level");
  return doc;
}

nlohmann::json ConfigReader::parseText(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(source, "", std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number out of range (1e999)
    throw ConfigError(source, "", std::string("not usable JSON: ") + e.what());
  }
}

ConfigReader::ConfigReader(const nlohmann::json& value, std::string file, std::string path)
    : value_(&value), file_(std::move(file)), path_(std::move(path)) {
  if (!value_->is_object()) {
    throw ConfigError(file_, path_, "expected an object");
  }
}

std::string ConfigReader::fieldName(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ConfigReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_, fieldName(key), what);
}

bool ConfigReader::has(const std::string& key) const {
  return value_->contains(key);
}

const nlohmann::json& ConfigReader::at(const std::string& key) const {
  auto it = value_->find(key);
  if (it == value_->end()) fail(key, "missing (required)");
  return *it;
}

ConfigReader ConfigReader::child(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_object()) fail(key, "expected an object");
  return ConfigReader(v, file_, fieldName(key));
}

std::optional<ConfigReader> ConfigReader::optionalChild(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return child(key);
}

std::vector<ConfigReader> ConfigReader::array(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array of objects");
  std::vector<ConfigReader> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string item = fieldName(key) + "[" + std::to_string(i) + "]";
    if (!v[i].is_object()) throw ConfigError(file_, item, "expected an object");
    out.emplace_back(v[i], file_, item);
  }
  return out;
}

std::vector<ConfigReader> ConfigReader::optionalArray(const std::string& key) const {
  if (!has(key)) return {};
  return array(key);
}

std::string ConfigReader::string(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.get<std::string>();
}

std::string ConfigReader::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

double ConfigReader::number(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number()) fail(key, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "expected a finite number");
  return d;
}

double ConfigReader::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

std::int64_t ConfigReader::whole(const std::string& key, std::int64_t low,
                                 std::int64_t high) const {
  const auto& v = at(key);
  const double d = v.is_number() ? v.get<double>() : std::nan("");
  if (!(d >= static_cast<double>(low) && d <= static_cast<double>(high)) || d != std::floor(d)) {
    fail(key,
         "expected a whole number from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return static_cast<std::int64_t>(d);
}

std::int64_t ConfigReader::whole(const std::string& key, std::int64_t fallback, std::int64_t low,
                                 std::int64_t high) const {
  return has(key) ? whole(key, low, high) : fallback;
}

bool ConfigReader::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.get<bool>();
}

Eigen::Vector3d ConfigReader::vec3(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
      !v[2].is_number()) {
    fail(key, "expected an array of three numbers [x, y, z]");
  }
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Eigen::Vector3d ConfigReader::vec3(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? vec3(key) : fallback;
}

std::string ConfigReader::choice(const std::string& key,
                                 const std::vector<std::string>& choices) const {
  const std::string value = string(key);
  for (const auto& c : choices) {
    if (c == value) return value;
  }
  std::string list;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  fail(key, "expected " + list + ", got '" + value + "'");
}

void ConfigReader::allowOnly(const std::vector<std::string>& known) const {
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = false;
    for (const auto& k : known) ok = ok || k == it.key();
    if (!ok) fail(it.key(), "unknown field");
  }
}

}  // namespace fetchworld
