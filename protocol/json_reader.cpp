// SPDX-License-Identifier: Apache-2.0
#include "protocol/json_reader.hpp"

#include <cmath>
#include <limits>

namespace navd::protocol {

namespace {
const nlohmann::json& null_json() {
  static const nlohmann::json kNull;
  return kNull;
}
const char* type_name(const nlohmann::json& j) { return j.type_name(); }
}  // namespace

JsonReader::JsonReader(const nlohmann::json& object, std::string path)
    : JsonReader(object, std::move(path), std::make_shared<std::string>()) {
  if (!object_.is_object()) fail("", std::string("expected an object, got ") + type_name(object_));
}

JsonReader::JsonReader(const nlohmann::json& object, std::string path, std::shared_ptr<std::string> error)
    : object_(object), path_(std::move(path)), error_(std::move(error)) {}

std::string JsonReader::path_of(const std::string& key) const {
  if (path_.empty()) return key.empty() ? "message" : key;
  return key.empty() ? path_ : path_ + "." + key;
}

void JsonReader::fail(const std::string& key, const std::string& what) {
  if (error_->empty()) *error_ = path_of(key) + ": " + what;
}

bool JsonReader::has(const char* key) const {
  return object_.is_object() && object_.find(key) != object_.end();
}

const nlohmann::json* JsonReader::field(const char* key, bool null_ok) {
  if (!ok() || !object_.is_object()) return nullptr;
  auto it = object_.find(key);
  if (it == object_.end()) {
    fail(key, "missing");
    return nullptr;
  }
  if (it->is_null() && !null_ok) {
    fail(key, "is null");
    return nullptr;
  }
  return &*it;
}

void JsonReader::number(const char* key, double& out) {
  const nlohmann::json* j = field(key, true);
  if (j == nullptr) return;
  if (j->is_null()) {
    out = std::numeric_limits<double>::quiet_NaN();
  } else if (j->is_number()) {
    out = j->get<double>();
  } else {
    fail(key, std::string("expected a number, got ") + type_name(*j));
  }
}

void JsonReader::integer(const char* key, std::int64_t& out) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return;
  if (j->is_number_integer()) {
    if (j->is_number_unsigned() && j->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail(key, "integer out of range");
      return;
    }
    out = j->get<std::int64_t>();
  } else {
    fail(key, std::string("expected an integer, got ") + type_name(*j));
  }
}

void JsonReader::count(const char* key, std::uint64_t& out) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return;
  if (j->is_number_unsigned()) {
    out = j->get<std::uint64_t>();
  } else if (j->is_number_integer()) {
    fail(key, "expected a count >= 0");
  } else {
    fail(key, std::string("expected a count, got ") + type_name(*j));
  }
}

void JsonReader::boolean(const char* key, bool& out) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return;
  if (j->is_boolean()) {
    out = j->get<bool>();
  } else {
    fail(key, std::string("expected true or false, got ") + type_name(*j));
  }
}

void JsonReader::string(const char* key, std::string& out) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return;
  if (j->is_string()) {
    out = j->get<std::string>();
  } else {
    fail(key, std::string("expected a string, got ") + type_name(*j));
  }
}

void JsonReader::optional_string(const char* key, std::optional<std::string>& out) {
  const nlohmann::json* j = field(key, true);
  if (j == nullptr) return;
  if (j->is_null()) {
    out.reset();
  } else if (j->is_string()) {
    out = j->get<std::string>();
  } else {
    fail(key, std::string("expected a string or null, got ") + type_name(*j));
  }
}

void JsonReader::vec3(const char* key, std::array<double, 3>& out) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return;
  if (!j->is_array() || j->size() != 3) {
    fail(key, "expected an array of 3 numbers");
    return;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& e = (*j)[i];
    if (e.is_null()) {
      out[i] = std::numeric_limits<double>::quiet_NaN();
    } else if (e.is_number()) {
      out[i] = e.get<double>();
    } else {
      fail(key, "expected an array of 3 numbers");
      return;
    }
  }
}

JsonReader JsonReader::object(const char* key) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return JsonReader(null_json(), path_of(key), error_);
  if (!j->is_object()) {
    fail(key, std::string("expected an object, got ") + type_name(*j));
    return JsonReader(null_json(), path_of(key), error_);
  }
  return JsonReader(*j, path_of(key), error_);
}

const nlohmann::json* JsonReader::array(const char* key) {
  const nlohmann::json* j = field(key);
  if (j == nullptr) return nullptr;
  if (!j->is_array()) {
    fail(key, std::string("expected an array, got ") + type_name(*j));
    return nullptr;
  }
  return j;
}

JsonReader JsonReader::element(const char* key, const nlohmann::json& e, std::size_t i) {
  const std::string path = path_of(key) + "[" + std::to_string(i) + "]";
  if (!e.is_object() && ok()) *error_ = path + ": expected an object, got " + type_name(e);
  return JsonReader(e.is_object() ? e : null_json(), path, error_);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json vec3_json(const std::array<double, 3>& v) {
  return nlohmann::json::array({number_or_null(v[0]), number_or_null(v[1]), number_or_null(v[2])});
}

std::optional<nlohmann::json> parse_json(const std::string& text, std::string& error) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = "malformed JSON";
    return std::nullopt;
  }
  return j;
}

}  // namespace navd::protocol

namespace navd::protocol {
std::string dump_compact(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}
}  // namespace navd::protocol
