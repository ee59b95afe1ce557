#include "policy/protocol.h"

#include <cmath>
#include <cstring>
#include <vector>

#include <msgpack.hpp>
#include <nlohmann/json.hpp>

namespace omniumi::policy {

struct MessageWriter::Impl {
  msgpack::sbuffer buf;
  msgpack::packer<msgpack::sbuffer> pk{&buf};
};

MessageWriter::MessageWriter(std::uint32_t fields) : impl_(new Impl) { impl_->pk.pack_map(fields); }
MessageWriter::~MessageWriter() { delete impl_; }

void MessageWriter::Str(const std::string& key, const std::string& value) {
  impl_->pk.pack(key);
  impl_->pk.pack(value);
}
void MessageWriter::Int(const std::string& key, std::int64_t value) {
  impl_->pk.pack(key);
  impl_->pk.pack(value);
}
void MessageWriter::Double(const std::string& key, double value) {
  impl_->pk.pack(key);
  impl_->pk.pack(value);
}
void MessageWriter::Json(const std::string& key, const nlohmann::json& value) {
  impl_->pk.pack(key);
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_msgpack(value);
  impl_->buf.write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

namespace {

void PackArray(msgpack::packer<msgpack::sbuffer>& pk, const Array& a) {
  pk.pack_map(3);
  pk.pack(std::string("dtype"));
  pk.pack(std::string(DTypeName(a.dtype)));
  pk.pack(std::string("shape"));
  pk.pack_array(static_cast<std::uint32_t>(a.shape.size()));
  for (const auto d : a.shape) pk.pack(d);
  pk.pack(std::string("data"));
  pk.pack_bin(static_cast<std::uint32_t>(a.data.size()));
  pk.pack_bin_body(reinterpret_cast<const char*>(a.data.data()),
                   static_cast<std::uint32_t>(a.data.size()));
}

bool KeyIs(const msgpack::object& o, const std::string& key) {
  return o.type == msgpack::type::STR && o.via.str.size == key.size() &&
         std::memcmp(o.via.str.ptr, key.data(), key.size()) == 0;
}

const msgpack::object* Find(const msgpack::object& map, const std::string& key) {
  for (std::uint32_t i = 0; i < map.via.map.size; ++i)
    if (KeyIs(map.via.map.ptr[i].key, key)) return &map.via.map.ptr[i].val;
  return nullptr;
}

constexpr std::size_t kMaxDepth = 32;  // nested maps/arrays; the protocol's deepest is 4

bool BinsByReference(msgpack::type::object_type type, std::size_t, void*) {
  return type == msgpack::type::BIN;
}

Array UnpackArray(const std::string& name, const msgpack::object& o) {
  if (o.type != msgpack::type::MAP)
    throw ProtocolError(name + ": expected an array map {dtype, shape, data}");
  const msgpack::object* dt = Find(o, "dtype");
  const msgpack::object* sh = Find(o, "shape");
  const msgpack::object* da = Find(o, "data");
  if (dt == nullptr || dt->type != msgpack::type::STR)
    throw ProtocolError(name + ": missing string 'dtype'");
  if (sh == nullptr || sh->type != msgpack::type::ARRAY)
    throw ProtocolError(name + ": missing list 'shape'");
  if (da == nullptr || (da->type != msgpack::type::BIN && da->type != msgpack::type::STR))
    throw ProtocolError(name + ": missing bytes 'data'");
  Array a;
  const std::string dtype(dt->via.str.ptr, dt->via.str.size);
  if (!ParseDType(dtype, &a.dtype))
    throw ProtocolError(name + ": dtype '" + dtype + "' (expected uint8, float32 or float64)");
  for (std::uint32_t i = 0; i < sh->via.array.size; ++i) {
    const msgpack::object& d = sh->via.array.ptr[i];
    if (d.type != msgpack::type::POSITIVE_INTEGER)
      throw ProtocolError(name + ": shape entries must be non-negative integers");
    a.shape.push_back(static_cast<std::int64_t>(d.via.u64));
  }
  const char* p = da->type == msgpack::type::BIN ? da->via.bin.ptr : da->via.str.ptr;
  const std::size_t n = da->type == msgpack::type::BIN ? da->via.bin.size : da->via.str.size;
  if (!a.Fits(n))
    throw ProtocolError(name + ": " + std::to_string(n) + " bytes do not fit its shape and dtype");
  a.data.assign(reinterpret_cast<const unsigned char*>(p),
                reinterpret_cast<const unsigned char*>(p) + n);
  return a;
}

}  // namespace

void MessageWriter::Arrays(const std::string& key, const ArrayMap& arrays) {
  impl_->pk.pack(key);
  impl_->pk.pack_map(static_cast<std::uint32_t>(arrays.size()));
  for (const auto& [name, a] : arrays) {
    impl_->pk.pack(name);
    PackArray(impl_->pk, a);
  }
}
void MessageWriter::OneArray(const std::string& key, const Array& array) {
  impl_->pk.pack(key);
  PackArray(impl_->pk, array);
}
const char* MessageWriter::data() const { return impl_->buf.data(); }
std::size_t MessageWriter::size() const { return impl_->buf.size(); }

struct Message::Impl {
  // The message's own copy of the bytes: binary fields are decoded by reference into it, so
  // they stay valid however long the caller's buffer (a zmq::message_t) lives.
  std::vector<char> bytes;
  msgpack::object_handle handle;
  msgpack::object root;
  const msgpack::object& Need(const std::string& key) const {
    const msgpack::object* o = Find(root, key);
    if (o == nullptr) throw ProtocolError("message has no '" + key + "'");
    return *o;
  }
};

Message::Message(const void* data, std::size_t size) : impl_(new Impl) {
  try {
    const char* p = static_cast<const char*>(data);
    impl_->bytes.assign(p, p + size);
    // No container can declare more entries than there are bytes left: without the limits a
    // 5-byte header declaring 2^32 entries makes the decoder allocate ~100 GB up front.
    const msgpack::unpack_limit limit(size, size, size, size, size, kMaxDepth);
    impl_->handle = msgpack::unpack(impl_->bytes.data(), size, BinsByReference, nullptr, limit);
  } catch (const std::exception& e) {
    delete impl_;
    impl_ = nullptr;
    throw ProtocolError(std::string("not a MessagePack message (") + e.what() + ")");
  }
  impl_->root = impl_->handle.get();
  if (impl_->root.type != msgpack::type::MAP) {
    delete impl_;
    impl_ = nullptr;
    throw ProtocolError("message is not a MessagePack map");
  }
}
Message::~Message() { delete impl_; }
Message::Message(Message&& o) noexcept : impl_(o.impl_) { o.impl_ = nullptr; }

bool Message::Has(const std::string& key) const { return Find(impl_->root, key) != nullptr; }

std::string Message::Str(const std::string& key) const {
  const msgpack::object& o = impl_->Need(key);
  if (o.type != msgpack::type::STR) throw ProtocolError("'" + key + "' is not a string");
  return {o.via.str.ptr, o.via.str.size};
}

double Message::Number(const std::string& key) const {
  const msgpack::object& o = impl_->Need(key);
  switch (o.type) {
    case msgpack::type::POSITIVE_INTEGER:
      return static_cast<double>(o.via.u64);
    case msgpack::type::NEGATIVE_INTEGER:
      return static_cast<double>(o.via.i64);
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return o.via.f64;
    default:
      throw ProtocolError("'" + key + "' is not a number");
  }
}

ArrayMap Message::Arrays(const std::string& key) const {
  const msgpack::object& o = impl_->Need(key);
  if (o.type != msgpack::type::MAP) throw ProtocolError("'" + key + "' is not a map of arrays");
  ArrayMap out;
  for (std::uint32_t i = 0; i < o.via.map.size; ++i) {
    const msgpack::object& k = o.via.map.ptr[i].key;
    if (k.type != msgpack::type::STR) throw ProtocolError("'" + key + "' has a non-string key");
    const std::string name(k.via.str.ptr, k.via.str.size);
    out.emplace(name, UnpackArray(key + "." + name, o.via.map.ptr[i].val));
  }
  return out;
}

Array Message::OneArray(const std::string& key) const { return UnpackArray(key, impl_->Need(key)); }

}  // namespace omniumi::policy
