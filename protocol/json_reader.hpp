// SPDX-License-Identifier: Apache-2.0
// Reading a JSON object field by field without exceptions: a missing or mistyped key records
// one error naming its path ("calibration.sigma.scale_factor: missing"); the first error wins
// and later reads become no-ops. Unknown extra keys are ignored (forward compatibility).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace navd::protocol {

class JsonReader {
 public:
  explicit JsonReader(const nlohmann::json& object, std::string path = "");

  bool ok() const { return error_->empty(); }
  const std::string& error() const { return *error_; }
  void fail(const std::string& key, const std::string& what);

  /// A number, or null for "unknown" (read as NaN).
  void number(const char* key, double& out);
  void integer(const char* key, std::int64_t& out);
  void count(const char* key, std::uint64_t& out);
  void boolean(const char* key, bool& out);
  void string(const char* key, std::string& out);
  /// A string or null.
  void optional_string(const char* key, std::optional<std::string>& out);
  void vec3(const char* key, std::array<double, 3>& out);
  /// A child object (reads from it report their own path); missing: an error.
  JsonReader object(const char* key);
  /// A child array; missing or not an array: an error and nullptr.
  const nlohmann::json* array(const char* key);
  /// A reader for element i of an array obtained from array(key).
  JsonReader element(const char* key, const nlohmann::json& e, std::size_t i);

  bool has(const char* key) const;
  /// The object being read (null when it was missing).
  const nlohmann::json& value() const { return object_; }

 private:
  JsonReader(const nlohmann::json& object, std::string path, std::shared_ptr<std::string> error);
  const nlohmann::json* field(const char* key, bool null_ok = false);
  std::string path_of(const std::string& key) const;

  const nlohmann::json& object_;
  std::string path_;
  std::shared_ptr<std::string> error_;
};

/// A finite number as itself, anything else as null.
nlohmann::json number_or_null(double v);
nlohmann::json vec3_json(const std::array<double, 3>& v);
/// Parse text into JSON without throwing; nullopt with the reason on bad input.
std::optional<nlohmann::json> parse_json(const std::string& text, std::string& error);

}  // namespace navd::protocol

namespace navd::protocol {
/// Compact one-line text; invalid UTF-8 in strings is replaced, never thrown.
std::string dump_compact(const nlohmann::json& j);
}  // namespace navd::protocol
