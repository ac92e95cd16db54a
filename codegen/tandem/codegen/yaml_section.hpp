// Reading one mapping of a YAML file (yaml-cpp) with errors that name the file, the line
// and the key: typed reads that remember the keys used, so that the keys left over are
// reported as unknown. Shared by the task files and the simulation's scenario files.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string>

#include "tandem/validation.hpp"

namespace tandem::codegen {

inline bool present(const YAML::Node& n) { return n.IsDefined() && !n.IsNull(); }

inline std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

// Throws Error (constructible from a message) on the first problem.
template <class Error>
class YamlSection {
 public:
  YamlSection(std::string file, YAML::Node node, std::string prefix)
      : file_(std::move(file)), node_(std::move(node)), prefix_(std::move(prefix)) {
    if (present(node_) && !node_.IsMap()) fail(node_, "expected a mapping, found " + show(node_));
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const int line = at.Mark().is_null() ? 0 : at.Mark().line + 1;
    throw Error(file_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void failKey(const char* key, const std::string& what) const {
    fail(lookup(key), prefix_ + key + ": " + what);
  }

  const std::string& prefix() const { return prefix_; }
  bool has(const char* key) const { return present(node_) && present(get(key)); }
  // The key's node, or the section's own (for the line of an error about a missing key).
  YAML::Node lookup(const char* key) const { return has(key) ? get(key) : node_; }

  double number(const char* key, double fallback) {
    used_.insert(key);
    if (!has(key)) return fallback;
    return scalar(get(key), key);
  }
  // A whole number in [0, 2^31 - 1] (a count), or `fallback` when the key is absent.
  int count(const char* key, int fallback) {
    const double v = number(key, fallback);
    if (!(v >= 0.0 && v <= 2147483647.0) || v != static_cast<double>(static_cast<long long>(v))) {
      failKey(key, "found " + show(get(key)) + ", allowed: a whole number >= 0");
    }
    return static_cast<int>(v);
  }
  bool flag(const char* key, bool fallback) {
    used_.insert(key);
    if (!has(key)) return fallback;
    const YAML::Node n = get(key);
    bool value = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) {
      failKey(key, "found " + show(n) + ", allowed: true or false");
    }
    return value;
  }
  std::string text(const char* key) {
    used_.insert(key);
    if (!has(key)) failKey(key, "missing (required)");
    const YAML::Node n = get(key);
    if (!n.IsScalar() || n.Scalar().empty()) failKey(key, "found " + show(n) + ", allowed: a file name");
    return n.Scalar();
  }
  // One of `options` (its index), or `fallback` when the key is absent.
  int choice(const char* key, std::initializer_list<const char*> options, int fallback) {
    used_.insert(key);
    if (!has(key)) return fallback;
    const YAML::Node n = get(key);
    std::string allowed;
    int index = 0;
    for (const char* option : options) {
      if (n.IsScalar() && n.Scalar() == option) return index;
      allowed += (index++ == 0 ? "" : " or ") + std::string(option);
    }
    failKey(key, "found " + show(n) + ", allowed: " + allowed);
    return fallback;
  }
  // A vector of K numbers, or one number for all K.
  template <int K>
  Eigen::Matrix<double, K, 1> vector(const char* key, const Eigen::Matrix<double, K, 1>& fallback) {
    used_.insert(key);
    if (!has(key)) return fallback;
    const YAML::Node n = get(key);
    if (n.IsScalar()) return Eigen::Matrix<double, K, 1>::Constant(scalar(n, key));
    if (!n.IsSequence() || n.size() != static_cast<size_t>(K)) {
      failKey(key, "found " + show(n) + ", allowed: one number or a list of " + std::to_string(K));
    }
    Eigen::Matrix<double, K, 1> v;
    for (int i = 0; i < K; ++i) v[i] = scalar(n[i], key);
    return v;
  }
  YamlSection child(const char* key) {
    used_.insert(key);
    return YamlSection(file_, has(key) ? get(key) : YAML::Node(), prefix_ + key + ".");
  }
  YAML::Node raw(const char* key) {
    used_.insert(key);
    return has(key) ? get(key) : YAML::Node();
  }
  void finish() const {
    if (!present(node_)) return;
    for (const auto& entry : node_) {
      const std::string key = entry.first.Scalar();
      if (!used_.count(key)) fail(entry.first, prefix_ + key + ": unknown key");
    }
  }
  // Reports a failed core validation at the key it names ("motion.v_th").
  void requireValid(const Validation& c, const char* group) const {
    if (c.ok()) return;
    std::string field = c.field;
    const std::string head = std::string(group) + ".";
    const std::string key = field.rfind(head, 0) == 0 ? field.substr(head.size()) : field;
    fail(lookup(key.c_str()),
         prefix_ + key + ": found " + show(lookup(key.c_str())) + ", allowed: " + c.reason);
  }

 private:
  YAML::Node get(const char* key) const {
    const YAML::Node& map = node_;  // const access: never inserts
    return map[key];
  }

  double scalar(const YAML::Node& n, const char* key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      fail(n, prefix_ + key + ": found " + show(n) + ", allowed: a finite number");
    }
    return v;
  }

  std::string file_;
  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> used_;
};

}  // namespace tandem::codegen
