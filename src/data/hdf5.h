#pragma once
// A thin RAII layer over libhdf5's C API: what the dataset writer and the replay reader need
// (groups, chunked gzip datasets of uint8/int64/float32/float64, scalar and string attributes).
// Errors throw core::UserError naming the file and the object.

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace omniumi::data {

// An HDF5 object id closed on destruction.
class H5Id {
 public:
  H5Id() = default;
  explicit H5Id(hid_t id) : id_(id) {}
  ~H5Id();
  H5Id(H5Id&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  H5Id& operator=(H5Id&& o) noexcept;
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  [[nodiscard]] hid_t get() const { return id_; }

 private:
  hid_t id_ = -1;
};

enum class H5Type { kU8, kI64, kF32, kF64 };

class H5Group {
 public:
  H5Group(H5Id id, std::string path, std::string file)
      : id_(std::move(id)), path_(std::move(path)), file_(std::move(file)) {}
  H5Group Create(const std::string& name) const;
  H5Group Open(const std::string& name) const;
  [[nodiscard]] bool Has(const std::string& name) const;
  // Chunked (one row of the first axis per chunk, at least 64 KiB) and gzip-compressed.
  void Write(const std::string& name, H5Type type, const std::vector<std::int64_t>& shape,
             const void* data) const;
  // Reads a whole dataset converted to double; its shape in *shape.
  std::vector<double> Read(const std::string& name, std::vector<std::int64_t>* shape) const;
  void Attr(const std::string& name, const std::string& value) const;
  void Attr(const std::string& name, double value) const;
  void Attr(const std::string& name, std::int64_t value) const;
  void Attr(const std::string& name, const std::vector<double>& value) const;
  [[nodiscard]] double AttrDouble(const std::string& name) const;
  [[nodiscard]] std::vector<double> AttrVector(const std::string& name) const;
  [[nodiscard]] std::string AttrString(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> Children() const;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  [[noreturn]] void Fail(const std::string& what) const;
  H5Id id_;
  std::string path_, file_;
};

class H5File {
 public:
  // Create (truncate) or open read-only; core::UserError naming the file when it fails.
  static H5File Create(const std::string& path);
  static H5File OpenReadOnly(const std::string& path);
  [[nodiscard]] H5Group Root() const;
  void Close();

 private:
  H5File(H5Id id, std::string path) : id_(std::move(id)), path_(std::move(path)) {}
  H5Id id_;
  std::string path_;
};

// Writes an HDF5 file through a temporary sibling (PATH.tmp-<pid>) renamed into place at the
// end: `write` fills it; on any exception the temporary is removed and the exception goes on, so
// an interrupted writer leaves no half-written file.
void WriteHdf5Atomically(const std::string& path, const std::function<void(H5File&)>& write);

}  // namespace omniumi::data
