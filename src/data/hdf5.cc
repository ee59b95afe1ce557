#include "data/hdf5.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/status.h"

namespace omniumi::data {

using core::UserError;

namespace {

hid_t NativeType(H5Type t) {
  switch (t) {
    case H5Type::kU8:
      return H5T_NATIVE_UINT8;
    case H5Type::kI64:
      return H5T_NATIVE_INT64;
    case H5Type::kF32:
      return H5T_NATIVE_FLOAT;
    case H5Type::kF64:
      return H5T_NATIVE_DOUBLE;
  }
  return H5T_NATIVE_DOUBLE;
}

std::size_t TypeSize(H5Type t) {
  switch (t) {
    case H5Type::kU8:
      return 1;
    case H5Type::kF32:
      return 4;
    default:
      return 8;
  }
}

// Errors are reported by us, once, not printed by the library.
void Quiet() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

}  // namespace

H5Id::~H5Id() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE:
      H5Fclose(id_);
      break;
    case H5I_GROUP:
      H5Gclose(id_);
      break;
    case H5I_DATASET:
      H5Dclose(id_);
      break;
    case H5I_DATASPACE:
      H5Sclose(id_);
      break;
    case H5I_ATTR:
      H5Aclose(id_);
      break;
    case H5I_DATATYPE:
      H5Tclose(id_);
      break;
    case H5I_GENPROP_LST:
      H5Pclose(id_);
      break;
    default:
      break;
  }
}

H5Id& H5Id::operator=(H5Id&& o) noexcept {
  if (this != &o) {
    H5Id tmp(id_);
    id_ = o.id_;
    o.id_ = -1;
  }
  return *this;
}

void H5Group::Fail(const std::string& what) const {
  throw UserError(file_ + ": " + path_ + ": " + what);
}

H5Group H5Group::Create(const std::string& name) const {
  H5Id g(H5Gcreate2(id_.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (g.get() < 0) Fail("cannot create group " + name);
  return {std::move(g), path_ + (path_ == "/" ? "" : "/") + name, file_};
}

H5Group H5Group::Open(const std::string& name) const {
  H5Id g(H5Gopen2(id_.get(), name.c_str(), H5P_DEFAULT));
  if (g.get() < 0) Fail("no group " + name);
  return {std::move(g), path_ + (path_ == "/" ? "" : "/") + name, file_};
}

bool H5Group::Has(const std::string& name) const {
  return H5Lexists(id_.get(), name.c_str(), H5P_DEFAULT) > 0;
}

void H5Group::Write(const std::string& name, H5Type type, const std::vector<std::int64_t>& shape,
                    const void* data) const {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  H5Id space(dims.empty() ? H5Screate(H5S_SCALAR)
                          : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  H5Id dcpl(H5Pcreate(H5P_DATASET_CREATE));
  bool empty = false;
  for (const auto d : dims) empty = empty || d == 0;
  if (!dims.empty() && !empty) {
    std::vector<hsize_t> chunk = dims;
    std::size_t row = TypeSize(type);
    for (std::size_t i = 1; i < dims.size(); ++i) row *= dims[i];
    chunk[0] = std::clamp<hsize_t>((64 * 1024) / std::max<std::size_t>(row, 1), 1, dims[0]);
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(dcpl.get(), 4);
  }
  H5Id ds(H5Dcreate2(id_.get(), name.c_str(), NativeType(type), space.get(), H5P_DEFAULT,
                     dcpl.get(), H5P_DEFAULT));
  if (ds.get() < 0) Fail("cannot create dataset " + name);
  if (!empty && H5Dwrite(ds.get(), NativeType(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    Fail("cannot write dataset " + name + " (disk full?)");
}

constexpr std::size_t kMaxReadNumbers = std::size_t{1} << 27;

std::vector<double> H5Group::Read(const std::string& name, std::vector<std::int64_t>* shape) const {
  H5Id ds(H5Dopen2(id_.get(), name.c_str(), H5P_DEFAULT));
  if (ds.get() < 0) Fail("no dataset " + name);
  H5Id space(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) Fail("cannot read the shape of dataset " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  // Checked before anything is allocated: a file can declare 2^40 readings in a few bytes.
  std::size_t n = 1;
  for (const auto d : dims) {
    if (d != 0 && n > kMaxReadNumbers / d)
      Fail("dataset " + name + " declares more than " + std::to_string(kMaxReadNumbers) +
           " numbers (the most read at once, 1 GiB)");
    n *= d;
  }
  shape->assign(dims.begin(), dims.end());
  std::vector<double> out(n);
  if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    Fail("cannot read dataset " + name + " as numbers");
  return out;
}

void H5Group::Attr(const std::string& name, const std::string& value) const {
  H5Id type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  H5Id space(H5Screate(H5S_SCALAR));
  H5Id a(H5Acreate2(id_.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char* p = value.c_str();
  if (a.get() < 0 || H5Awrite(a.get(), type.get(), &p) < 0) Fail("cannot write attribute " + name);
}

void H5Group::Attr(const std::string& name, double value) const {
  H5Id space(H5Screate(H5S_SCALAR));
  H5Id a(H5Acreate2(id_.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                    H5P_DEFAULT));
  if (a.get() < 0 || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    Fail("cannot write attribute " + name);
}

void H5Group::Attr(const std::string& name, std::int64_t value) const {
  H5Id space(H5Screate(H5S_SCALAR));
  H5Id a(
      H5Acreate2(id_.get(), name.c_str(), H5T_NATIVE_INT64, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (a.get() < 0 || H5Awrite(a.get(), H5T_NATIVE_INT64, &value) < 0)
    Fail("cannot write attribute " + name);
}

void H5Group::Attr(const std::string& name, const std::vector<double>& value) const {
  const hsize_t n = value.size();
  H5Id space(H5Screate_simple(1, &n, nullptr));
  H5Id a(H5Acreate2(id_.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                    H5P_DEFAULT));
  if (a.get() < 0 || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, value.data()) < 0)
    Fail("cannot write attribute " + name);
}

std::vector<double> H5Group::AttrVector(const std::string& name) const {
  H5Id a(H5Aopen(id_.get(), name.c_str(), H5P_DEFAULT));
  if (a.get() < 0) Fail("no attribute " + name);
  H5Id space(H5Aget_space(a.get()));
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (H5Aread(a.get(), H5T_NATIVE_DOUBLE, out.data()) < 0)
    Fail("attribute " + name + " is not numeric");
  return out;
}

double H5Group::AttrDouble(const std::string& name) const {
  const std::vector<double> v = AttrVector(name);
  if (v.size() != 1) Fail("attribute " + name + " is not a scalar");
  return v[0];
}

std::string H5Group::AttrString(const std::string& name) const {
  H5Id a(H5Aopen(id_.get(), name.c_str(), H5P_DEFAULT));
  if (a.get() < 0) Fail("no attribute " + name);
  H5Id type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  char* p = nullptr;
  if (H5Aread(a.get(), type.get(), &p) < 0 || p == nullptr)
    Fail("attribute " + name + " is not a string");
  std::string out(p);
  H5free_memory(p);
  return out;
}

std::vector<std::string> H5Group::Children() const {
  std::vector<std::string> out;
  H5G_info_t info;
  if (H5Gget_info(id_.get(), &info) < 0) return out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t n =
        H5Lget_name_by_idx(id_.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(std::max<ssize_t>(n, 0)), '\0');
    H5Lget_name_by_idx(id_.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1,
                       H5P_DEFAULT);
    out.push_back(name);
  }
  return out;
}

H5File H5File::Create(const std::string& path) {
  Quiet();
  H5Id f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (f.get() < 0) throw UserError(path + ": cannot create the HDF5 file");
  return {std::move(f), path};
}

H5File H5File::OpenReadOnly(const std::string& path) {
  Quiet();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw UserError(path + ": not an HDF5 file (or missing)");
  H5Id f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (f.get() < 0) throw UserError(path + ": cannot open the HDF5 file");
  return {std::move(f), path};
}

H5Group H5File::Root() const {
  H5Id g(H5Gopen2(id_.get(), "/", H5P_DEFAULT));
  if (g.get() < 0) throw UserError(path_ + ": cannot open the root group");
  return {std::move(g), "/", path_};
}

void H5File::Close() {
  if (id_.get() >= 0 && H5Fflush(id_.get(), H5F_SCOPE_GLOBAL) < 0)
    throw UserError(path_ + ": cannot flush (disk full?)");
  id_ = H5Id();
}

void WriteHdf5Atomically(const std::string& path, const std::function<void(H5File&)>& write) {
  core::WriteAtomically(path, path, [&](const std::string& tmp) {
    H5File file = H5File::Create(tmp);
    write(file);
    file.Close();
  });
}

}  // namespace omniumi::data
