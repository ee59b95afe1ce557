#pragma once
// The policy-server wire format (docs/policy_protocol.md): one MessagePack map per ZeroMQ
// message, string keys; arrays as {"dtype": "uint8"|"float32"|"float64", "shape": [..],
// "data": bin (row-major, little-endian)}.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "policy/wire.h"

namespace omniumi::policy {

constexpr int kProtocolVersion = 1;

// The largest reply the twin accepts (ZMQ_MAXMSGSIZE on its socket): a chunk of the most rows
// (kMaxActionRows x 13 float64 = 104 KiB) with room for an error text or extra keys.
constexpr std::int64_t kMaxReplyBytes = 1 << 20;

// A message that is not a map, lacks a key or has a value of the wrong type.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Builds a map of `fields` entries (exactly that many calls follow).
class MessageWriter {
 public:
  explicit MessageWriter(std::uint32_t fields);
  ~MessageWriter();
  MessageWriter(const MessageWriter&) = delete;
  MessageWriter& operator=(const MessageWriter&) = delete;
  void Str(const std::string& key, const std::string& value);
  void Int(const std::string& key, std::int64_t value);
  void Double(const std::string& key, double value);
  void Json(const std::string& key, const nlohmann::json& value);
  void Arrays(const std::string& key, const ArrayMap& arrays);
  void OneArray(const std::string& key, const Array& array);
  [[nodiscard]] const char* data() const;
  [[nodiscard]] std::size_t size() const;

 private:
  struct Impl;
  Impl* impl_;
};

// A decoded message; arrays are copied out on request.
class Message {
 public:
  // ProtocolError when the bytes are not a MessagePack map.
  Message(const void* data, std::size_t size);
  ~Message();
  Message(Message&&) noexcept;
  Message(const Message&) = delete;
  Message& operator=(const Message&) = delete;
  [[nodiscard]] bool Has(const std::string& key) const;
  [[nodiscard]] std::string Str(const std::string& key) const;
  [[nodiscard]] double Number(const std::string& key) const;
  [[nodiscard]] ArrayMap Arrays(const std::string& key) const;
  // A single array value under `key`.
  [[nodiscard]] Array OneArray(const std::string& key) const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace omniumi::policy
