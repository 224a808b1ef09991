#pragma once
// What the JSONL codec's topics share (record/src only): the header keys of every line and a
// reader of one object's keys that reports the line, the key and what is wrong.
#include <cstdint>
#include <limits>
#include <set>
#include <string>

// GCC 12 reports a false "potential null pointer dereference" inside nlohmann's to_json
// once it is inlined here with -O2; the warning is about the library's code, not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <nlohmann/json.hpp>
#pragma GCC diagnostic pop

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/validate.hpp"

namespace vg::record::detail {

using nlohmann::json;

inline void put_header(json& j, const char* topic, const SampleHeader& h, bool with_stamp = true) {
  j["topic"] = topic;
  j["frame"] = h.frame;
  if (with_stamp) j["stamp_ns"] = h.capture_ns;
  if (h.publish_ns != 0) j["publish_ns"] = h.publish_ns;
  j["device"] = h.device;
}

inline const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_float:
      return "a real number";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    default:
      return "an unsupported value";
  }
}

// Reads the keys of one object, remembering which were used so the rest can be reported.
class Fields {
 public:
  Fields(const json& j, std::size_t line) : j_(j), line_(line) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw JsonlError(line_, field, what);
  }

  // nullptr when the key is absent or null.
  const json* find(const char* key) {
    used_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end() || it->is_null()) return nullptr;
    return &*it;
  }
  const json& need(const char* key) {
    const json* v = find(key);
    if (!v) fail(key, "missing");
    return *v;
  }

  std::int64_t int64(const char* key, const json& v) const {
    if (v.is_number_unsigned()) {
      if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) fail(key, "too large");
      return static_cast<std::int64_t>(v.get<std::uint64_t>());
    }
    if (!v.is_number_integer()) fail(key, std::string("expected an integer, got ") + type_name(v));
    return v.get<std::int64_t>();
  }
  std::int64_t int64(const char* key) { return int64(key, need(key)); }
  std::int64_t int64_or(const char* key, std::int64_t fallback) {
    const json* v = find(key);
    return v ? int64(key, *v) : fallback;
  }
  int small_int(const char* key, const json& v) const {
    const std::int64_t x = int64(key, v);
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) {
      fail(key, "out of range");
    }
    return static_cast<int>(x);
  }
  int int_or(const char* key, int fallback) {
    const json* v = find(key);
    return v ? small_int(key, *v) : fallback;
  }
  std::uint64_t uint64(const char* key) {
    const json& v = need(key);
    if (v.is_number_unsigned()) return v.get<std::uint64_t>();
    if (v.is_number_integer()) fail(key, "negative");
    fail(key, std::string("expected an integer, got ") + type_name(v));
  }
  double number(const char* key, const json& v) const {
    if (!v.is_number()) fail(key, std::string("expected a number, got ") + type_name(v));
    return v.get<double>();
  }
  double number(const char* key) { return number(key, need(key)); }
  std::optional<double> opt_number(const char* key) {
    const json* v = find(key);
    if (!v) return std::nullopt;
    return number(key, *v);
  }
  bool boolean(const char* key) {
    const json& v = need(key);
    if (!v.is_boolean()) fail(key, std::string("expected true or false, got ") + type_name(v));
    return v.get<bool>();
  }
  std::string string(const char* key) {
    const json& v = need(key);
    if (!v.is_string()) fail(key, std::string("expected a string, got ") + type_name(v));
    return v.get<std::string>();
  }
  template <std::size_t N>
  std::array<double, N> numbers(const char* key, const json& v) const {
    if (!v.is_array() || v.size() != N) {
      fail(key, "expected an array of " + std::to_string(N) + " numbers, got " +
                    (v.is_array() ? "an array of " + std::to_string(v.size()) : type_name(v)));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(key, v[i]);
    return out;
  }
  template <std::size_t N>
  std::optional<std::array<double, N>> opt_numbers(const char* key) {
    const json* v = find(key);
    if (!v) return std::nullopt;
    return numbers<N>(key, *v);
  }
  TrackingState state() {
    const std::string text = string("state");
    auto s = tracking_state_from_string(text);
    if (!s) fail("state", "unknown state \"" + text + "\" (tracking, lost or initialising)");
    return *s;
  }
  SampleHeader header() {
    SampleHeader h;
    h.device = string("device");
    h.frame = int64("frame");
    const std::int64_t stamp = int64_or("stamp_ns", -1);
    const std::int64_t capture = int64_or("capture_ns", -1);
    if (stamp >= 0 && capture >= 0 && stamp != capture) {
      fail("capture_ns", "differs from stamp_ns (they are the same capture stamp)");
    }
    h.capture_ns = stamp >= 0 ? stamp : (capture >= 0 ? capture : 0);
    if (stamp < -1 || capture < -1) fail(stamp < -1 ? "stamp_ns" : "capture_ns", "negative");
    h.publish_ns = int64_or("publish_ns", 0);
    return h;
  }
  void reject_unknown() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!used_.count(it.key())) fail(it.key(), "unknown key");
    }
  }

 private:
  const json& j_;
  std::size_t line_;
  std::set<std::string, std::less<>> used_{"topic"};
};

}  // namespace vg::record::detail
