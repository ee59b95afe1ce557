#pragma once
// A validating view of a YAML mapping: every accessor names the file and the key path in its
// error ("scenes/x.yaml: arm.stiffness: expected 7 numbers, got 6"), and Finish() rejects
// unknown keys (usually typos). Used by every configuration loader.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/status.h"
#include "core/utf8.h"

namespace omniumi::sim {

// A scalar's text as yaml-cpp decoded it. yaml-cpp 0.7 writes some escapes as a raw byte
// ("\\_" becomes 0xA0, not U+00A0's two bytes), so text that was UTF-8 in the file can come out
// of an escape as text that is not, and would fail later in a JSON record: refused here.
inline std::string Utf8Scalar(const YAML::Node& n, const std::string& where) {
  std::string text = n.Scalar();
  if (core::FirstNonUtf8(text) < text.size())
    throw core::UserError(where + ": not UTF-8 text (after its escapes are read)");
  return text;
}

// A YAML mapping with the file and key path for messages; records which keys were used so that
// unknown keys are reported.
class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail("", "expected a mapping of keys to values");
  }

  // "FILE: PATH.KEY" (or "FILE" at the top): where every message starts.
  std::string Where(const std::string& key) const {
    const std::string field = path_.empty() ? key : (key.empty() ? path_ : path_ + "." + key);
    return file_ + (field.empty() ? "" : ": " + field);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw core::UserError(Where(key) + ": " + what);
  }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node Get(const std::string& key, bool required) {
    used_.insert(key);
    YAML::Node v = node_[key];
    if (!v && required) Fail(key, "missing required field");
    return v;
  }

  double Number(const std::string& key, std::optional<double> fallback, double lo = -INFINITY,
                double hi = INFINITY) {
    YAML::Node v = Get(key, !fallback.has_value());
    if (!v) return *fallback;
    double x = 0.0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x)) {
      Fail(key, "expected a finite number");
    }
    if (x < lo || x > hi) {
      Fail(key, "value " + std::to_string(x) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    }
    return x;
  }

  std::string String(const std::string& key, std::optional<std::string> fallback) {
    YAML::Node v = Get(key, !fallback.has_value());
    if (!v) return *fallback;
    if (!v.IsScalar()) Fail(key, "expected a string");
    return Utf8Scalar(v, Where(key));
  }

  bool Bool(const std::string& key, std::optional<bool> fallback) {
    YAML::Node v = Get(key, !fallback.has_value());
    if (!v) return *fallback;
    bool b = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b)) Fail(key, "expected true or false");
    return b;
  }

  std::vector<double> Numbers(const std::string& key, std::optional<size_t> size,
                              double lo = -INFINITY) {
    YAML::Node v = Get(key, true);
    if (!v.IsSequence()) Fail(key, "expected a list of numbers");
    if (size && v.size() != *size) {
      Fail(key, "expected " + std::to_string(*size) + " numbers, got " + std::to_string(v.size()));
    }
    std::vector<double> out;
    for (size_t i = 0; i < v.size(); ++i) {
      double x = 0.0;
      if (!v[i].IsScalar() || !YAML::convert<double>::decode(v[i], x) || !std::isfinite(x)) {
        Fail(key, "entry " + std::to_string(i) + " is not a finite number");
      }
      if (x < lo) Fail(key, "entry " + std::to_string(i) + " must be >= " + std::to_string(lo));
      out.push_back(x);
    }
    return out;
  }

  std::vector<std::string> Strings(const std::string& key) {
    YAML::Node v = Get(key, true);
    if (!v.IsSequence() || v.size() == 0) Fail(key, "expected a non-empty list of names");
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) {
      if (!v[i].IsScalar()) Fail(key, "entry " + std::to_string(i) + " is not a name");
      out.push_back(Utf8Scalar(v[i], Where(key)));
    }
    return out;
  }

  YamlNode Child(const std::string& key) {
    return YamlNode(Get(key, true), file_, path_.empty() ? key : path_ + "." + key);
  }

  // Call after reading every field: unknown keys are errors (they are usually typos).
  void Finish() const {
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) Fail("", "a key that is a list or a mapping (keys are names)");
      const auto key = Utf8Scalar(kv.first, Where(""));
      if (!used_.count(key)) Fail(key, "unknown key");
    }
  }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> used_;
};

// A mapping key as text; a complex key (`? [a, b]`, which yaml-cpp cannot convert: it made an
// "internal error") is a core::UserError naming `where`.
inline std::string KeyText(const YAML::Node& key, const std::string& where) {
  if (!key.IsScalar())
    throw core::UserError(where + ": a key that is a list or a mapping (keys are names)");
  return Utf8Scalar(key, where);
}

// Parses YAML text read from `where`; text that is not UTF-8 (which would reach the JSON
// records and fail there) or a syntax error -> core::UserError with the line.
inline YAML::Node ParseYamlText(const std::string& text, const std::string& where) {
  const std::size_t bad = core::FirstNonUtf8(text);
  if (bad < text.size()) {
    const auto line =
        std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
    throw core::UserError(where + ": line " + std::to_string(line + 1) +
                          ": not UTF-8 text (YAML files are UTF-8)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw core::UserError(where + ": invalid YAML: " + e.msg + " (line " +
                          std::to_string(e.mark.line + 1) + ")");
  }
}

// Parses a YAML file (a regular file of at most 16 MiB); anything else -> core::UserError.
inline YAML::Node ParseYamlFile(const std::string& path) {
  constexpr std::uintmax_t kMaxBytes = 16u << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::UserError(path + ": file not found");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw core::UserError(path + ": cannot read (" + ec.message() + ")");
  if (bytes > kMaxBytes)
    throw core::UserError(path + ": " + std::to_string(bytes) +
                          " bytes: larger than any configuration file (16 MiB)");
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size())))
    throw core::UserError(path + ": cannot read the file");
  return ParseYamlText(text, path);
}

}  // namespace omniumi::sim
