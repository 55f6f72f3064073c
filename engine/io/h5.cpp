#include "io/h5.hpp"

namespace amoeba::h5 {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw Error("hdf5: " + what);
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

struct SilenceErrors {
  // The HDF5 default handler prints a stack to stderr on every failed probe; we report ourselves.
  SilenceErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const SilenceErrors silence_errors;

Handle open_dataset(hid_t loc, const std::string& path) {
  return Handle(check(H5Dopen2(loc, path.c_str(), H5P_DEFAULT), "cannot open dataset " + path),
                H5Dclose);
}

Handle file_space(hid_t dset, const std::string& path) {
  return Handle(check(H5Dget_space(dset), "no dataspace for " + path), H5Sclose);
}

std::vector<hsize_t> space_dims(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank > H5S_MAX_RANK) fail("implausible dataspace rank");
  std::vector<hsize_t> d(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, d.data(), nullptr);
  return d;
}

// Values a damaged file may claim: a dataset larger than what it stores, dims whose product
// overflows, an attribute holding many values where one is read. Checked before any buffer
// is sized from them, so that the library never writes past one.
constexpr hsize_t kMaxElements = hsize_t{1} << 28;  // 2 GiB of doubles
constexpr std::size_t kMaxStringBytes = std::size_t{64} << 20;

hsize_t element_count(const std::vector<hsize_t>& d, const std::string& path) {
  hsize_t n = 1;
  for (hsize_t x : d) {
    if (x != 0 && n > kMaxElements / x) fail(path + ": implausibly large dataspace");
    n *= x;
  }
  if (n > kMaxElements) fail(path + ": implausibly large dataspace");
  return n;
}

constexpr const char* kTruncated =
    ": dataset stores fewer values than its shape says (truncated file?)";

// Whether every chunk of rows [first, last] of a chunked dataset is on disk. Compressed data is
// smaller than its values, so there the chunks are counted instead of the bytes.
bool chunks_stored(hid_t dset, hid_t dcpl, const std::vector<hsize_t>& d, hsize_t first,
                   hsize_t last) {
  if (d.empty()) return false;
  std::vector<hsize_t> chunk(d.size());
  if (H5Pget_chunk(dcpl, static_cast<int>(d.size()), chunk.data()) != static_cast<int>(d.size()))
    return false;
  for (hsize_t c : chunk)
    if (c == 0) return false;
  // Every chunk origin in the rows asked for, the last dimension fastest.
  std::vector<hsize_t> offset(d.size(), 0);
  offset[0] = first - first % chunk[0];
  while (true) {
    hsize_t bytes = 0;
    if (H5Dget_chunk_storage_size(dset, offset.data(), &bytes) < 0 || bytes == 0) return false;
    std::size_t k = d.size();
    while (k-- > 0) {
      offset[k] += chunk[k];
      if (offset[k] < (k == 0 ? last + 1 : d[k])) break;
      if (k == 0) return true;
      offset[k] = 0;
    }
  }
}

// A dataset cannot hold more values than the bytes it stores (we never write sparse data):
// checked for the rows [first, last] that are about to be read.
void check_stored(hid_t dset, const std::vector<hsize_t>& d, hsize_t first, hsize_t last,
                  const std::string& path) {
  const hsize_t n = element_count(d, path);
  if (n == 0) return;
  Handle type(check(H5Dget_type(dset), "no datatype for " + path), H5Tclose);
  const std::size_t size = H5Tget_size(type.get());
  if (H5Tget_class(type.get()) != H5T_FLOAT && H5Tget_class(type.get()) != H5T_INTEGER)
    fail(path + ": not a numeric dataset");
  if (size == 0) fail(path + kTruncated);
  Handle dcpl(check(H5Dget_create_plist(dset), "no creation properties for " + path), H5Pclose);
  if (H5Pget_nfilters(dcpl.get()) > 0) {
    if (!chunks_stored(dset, dcpl.get(), d, first, last)) fail(path + kTruncated);
  } else if (H5Dget_storage_size(dset) < n * size) {
    fail(path + kTruncated);
  }
}

Handle open_attr(hid_t obj, const std::string& name) {
  Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "no attribute " + name), H5Aclose);
  Handle space(check(H5Aget_space(attr.get()), "no dataspace for attribute " + name), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute " + name + " does not hold exactly one value");
  return attr;
}

void replace_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
}

template <class T>
void write_scalar_attr(hid_t obj, const std::string& name, hid_t type, const T& value) {
  replace_attr(obj, name);
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle attr(check(H5Acreate2(obj, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create attribute " + name),
              H5Aclose);
  check_status(H5Awrite(attr.get(), type, &value), "cannot write attribute " + name);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

Handle open_file(const std::string& path, Mode mode) {
  hid_t id = -1;
  switch (mode) {
    case Mode::read:
      id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      break;
    case Mode::read_write:
      id = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
      break;
    case Mode::truncate:
      return create_file(path, 0);
  }
  return Handle(check(id, "cannot open file " + path), H5Fclose);
}

Handle create_file(const std::string& path, hsize_t userblock) {
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "fapl"), H5Pclose);
  check_status(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST),
               "libver bounds");
  Handle fcpl(check(H5Pcreate(H5P_FILE_CREATE), "fcpl"), H5Pclose);
  if (userblock) check_status(H5Pset_userblock(fcpl.get(), userblock), "userblock");
  return Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                      "cannot create file " + path),
                H5Fclose);
}

void flush(hid_t file) {
  check_status(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush failed");
}

bool exists(hid_t loc, const std::string& path) {
  // Walk the path so that a missing intermediate group is "absent", not an error.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (!prefix.empty() && prefix != "/" && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (pos == std::string::npos) return true;
  }
}

Handle open_group(hid_t loc, const std::string& path) {
  return Handle(check(H5Gopen2(loc, path.c_str(), H5P_DEFAULT), "cannot open group " + path),
                H5Gclose);
}

Handle require_group(hid_t loc, const std::string& path) {
  if (exists(loc, path)) return open_group(loc, path);
  Handle lcpl(check(H5Pcreate(H5P_LINK_CREATE), "lcpl"), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return Handle(check(H5Gcreate2(loc, path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "cannot create group " + path),
                H5Gclose);
}

void write_attr(hid_t obj, const std::string& name, const std::string& value) {
  replace_attr(obj, name);
  Handle type(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  Handle attr(
      check(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
            "cannot create attribute " + name),
      H5Aclose);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check_status(H5Awrite(attr.get(), type.get(), padded.data()), "cannot write attribute " + name);
}

void write_attr(hid_t obj, const std::string& name, double value) {
  write_scalar_attr(obj, name, H5T_NATIVE_DOUBLE, value);
}

void write_attr(hid_t obj, const std::string& name, std::int64_t value) {
  write_scalar_attr(obj, name, H5T_NATIVE_INT64, value);
}

bool has_attr(hid_t obj, const std::string& name) {
  return H5Aexists(obj, name.c_str()) > 0;
}

std::string read_attr_string(hid_t obj, const std::string& name) {
  Handle attr = open_attr(obj, name);
  Handle type(check(H5Aget_type(attr.get()), "attribute type " + name), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute " + name + " is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* raw = nullptr;
    Handle mem(check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    check_status(H5Aread(attr.get(), mem.get(), &raw), "cannot read attribute " + name);
    std::string out = raw ? raw : "";
    H5free_memory(raw);
    return out;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > kMaxStringBytes) fail("attribute " + name + " has an implausible size");
  std::string out(size, '\0');
  check_status(H5Aread(attr.get(), type.get(), out.data()), "cannot read attribute " + name);
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

double read_attr_double(hid_t obj, const std::string& name) {
  Handle attr = open_attr(obj, name);
  double v = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), "cannot read attribute " + name);
  return v;
}

std::int64_t read_attr_int(hid_t obj, const std::string& name) {
  Handle attr = open_attr(obj, name);
  std::int64_t v = 0;
  check_status(H5Aread(attr.get(), H5T_NATIVE_INT64, &v), "cannot read attribute " + name);
  return v;
}

void write_array(hid_t loc, const std::string& path, const std::vector<hsize_t>& d,
                 const double* data) {
  if (exists(loc, path)) H5Ldelete(loc, path.c_str(), H5P_DEFAULT);
  Handle space(check(H5Screate_simple(static_cast<int>(d.size()), d.data(), nullptr), "space"),
               H5Sclose);
  Handle lcpl(check(H5Pcreate(H5P_LINK_CREATE), "lcpl"), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle dset(check(H5Dcreate2(loc, path.c_str(), H5T_NATIVE_DOUBLE, space.get(), lcpl.get(),
                               H5P_DEFAULT, H5P_DEFAULT),
                    "cannot create dataset " + path),
              H5Dclose);
  check_status(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
               "cannot write dataset " + path);
}

bool filter_available(H5Z_filter_t filter) {
  unsigned int config = 0;
  return H5Zfilter_avail(filter) > 0 && H5Zget_filter_info(filter, &config) >= 0 &&
         (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) && (config & H5Z_FILTER_CONFIG_DECODE_ENABLED);
}

bool compression_available() {
  return filter_available(H5Z_FILTER_DEFLATE) && filter_available(H5Z_FILTER_SHUFFLE);
}

void create_rows(hid_t loc, const std::string& path, const std::vector<hsize_t>& row_dims,
                 const Storage& storage) {
  std::vector<hsize_t> d{0}, maxd{H5S_UNLIMITED}, chunk{1};
  for (hsize_t r : row_dims) {
    d.push_back(r);
    maxd.push_back(r);
    chunk.push_back(r);
  }
  // 1-D series are chunked in blocks of rows; field rows are one chunk each.
  if (row_dims.empty()) chunk[0] = 256;
  Handle space(check(H5Screate_simple(static_cast<int>(d.size()), d.data(), maxd.data()), "space"),
               H5Sclose);
  Handle dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "dcpl"), H5Pclose);
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  if (storage.decimal_digits >= 0) {
    if (!filter_available(H5Z_FILTER_SCALEOFFSET))
      fail("this HDF5 library cannot write scale-offset datasets: " + path);
    check_status(H5Pset_scaleoffset(dcpl.get(), H5Z_SO_FLOAT_DSCALE, storage.decimal_digits),
                 "scale-offset filter for " + path);
  }
  if (storage.deflate > 0) {
    if (!compression_available())
      fail("this HDF5 library cannot write compressed datasets (deflate, shuffle): " + path);
    // Shuffle groups the bytes of equal significance, which deflate then finds runs in.
    if (storage.decimal_digits < 0)
      check_status(H5Pset_shuffle(dcpl.get()), "shuffle filter for " + path);
    check_status(H5Pset_deflate(dcpl.get(), static_cast<unsigned>(storage.deflate)),
                 "deflate filter for " + path);
  }
  Handle lcpl(check(H5Pcreate(H5P_LINK_CREATE), "lcpl"), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  const hid_t type = storage.float32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
  Handle dset(
      check(H5Dcreate2(loc, path.c_str(), type, space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
            "cannot create dataset " + path),
      H5Dclose);
}

void append_rows(hid_t loc, const std::string& path, hsize_t nrows, const double* data) {
  if (nrows == 0) return;
  Handle dset = open_dataset(loc, path);
  std::vector<hsize_t> d = space_dims(file_space(dset.get(), path).get());
  const hsize_t old_rows = d[0];
  d[0] += nrows;
  check_status(H5Dset_extent(dset.get(), d.data()), "cannot extend " + path);
  Handle space = file_space(dset.get(), path);
  std::vector<hsize_t> start(d.size(), 0), count = d;
  start[0] = old_rows;
  count[0] = nrows;
  check_status(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                   nullptr),
               "hyperslab " + path);
  Handle mem(check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "mem"),
             H5Sclose);
  check_status(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, data),
               "cannot append to " + path);
}

void resize_rows(hid_t loc, const std::string& path, hsize_t nrows) {
  Handle dset = open_dataset(loc, path);
  std::vector<hsize_t> d = space_dims(file_space(dset.get(), path).get());
  d[0] = nrows;
  check_status(H5Dset_extent(dset.get(), d.data()), "cannot resize " + path);
}

std::vector<hsize_t> dims(hid_t loc, const std::string& path) {
  Handle dset = open_dataset(loc, path);
  return space_dims(file_space(dset.get(), path).get());
}

std::size_t value_size(hid_t loc, const std::string& path) {
  Handle dset = open_dataset(loc, path);
  Handle type(check(H5Dget_type(dset.get()), "no datatype for " + path), H5Tclose);
  return H5Tget_size(type.get());
}

std::vector<double> read_all(hid_t loc, const std::string& path) {
  Handle dset = open_dataset(loc, path);
  const auto d = space_dims(file_space(dset.get(), path).get());
  const hsize_t n = element_count(d, path);
  if (d.empty() || d[0] > 0) check_stored(dset.get(), d, 0, d.empty() ? 0 : d[0] - 1, path);
  std::vector<double> out(n);
  if (n > 0)
    check_status(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()),
                 "cannot read " + path);
  return out;
}

std::vector<double> read_row(hid_t loc, const std::string& path, hsize_t row) {
  Handle dset = open_dataset(loc, path);
  Handle space = file_space(dset.get(), path);
  auto d = space_dims(space.get());
  if (d.empty() || row >= d[0]) fail(path + ": row " + std::to_string(row) + " out of range");
  std::vector<hsize_t> start(d.size(), 0), count = d;
  start[0] = row;
  count[0] = 1;
  check_stored(dset.get(), d, row, row, path);
  check_status(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                                   nullptr),
               "hyperslab " + path);
  const hsize_t n = element_count(count, path);
  Handle mem(check(H5Screate_simple(1, &n, nullptr), "mem"), H5Sclose);
  std::vector<double> out(n);
  check_status(
      H5Dread(dset.get(), H5T_NATIVE_DOUBLE, mem.get(), space.get(), H5P_DEFAULT, out.data()),
      "cannot read " + path);
  return out;
}

}  // namespace amoeba::h5
