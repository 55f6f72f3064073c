#pragma once
// Thin RAII layer over the HDF5 C API, shared by the engine (writer) and the analysis (reader).
// Every failure throws h5::Error with the object path, so a damaged file gives one clear line.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace amoeba::h5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

enum class Mode { read, read_write, truncate };

// New files use the HDF5 1.10 format, whose metadata (superblock, object headers, chunk
// indexes) carries checksums: a damaged file fails the check instead of being decoded.
// `userblock` bytes (0 or a power of two >= 512) are reserved at the start for the caller.
Handle open_file(const std::string& path, Mode mode);
Handle create_file(const std::string& path, hsize_t userblock);
void flush(hid_t file);

bool exists(hid_t loc, const std::string& path);
Handle open_group(hid_t loc, const std::string& path);
Handle require_group(hid_t loc, const std::string& path);

void write_attr(hid_t obj, const std::string& name, const std::string& value);
void write_attr(hid_t obj, const std::string& name, double value);
void write_attr(hid_t obj, const std::string& name, std::int64_t value);
bool has_attr(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
double read_attr_double(hid_t obj, const std::string& name);
std::int64_t read_attr_int(hid_t obj, const std::string& name);

// Fixed-size dataset (overwritten if present).
void write_array(hid_t loc, const std::string& path, const std::vector<hsize_t>& dims,
                 const double* data);

// How an extendible dataset keeps its values on disk. Callers always pass and get doubles:
// HDF5 converts on write and on read, so a reader never needs to know.
struct Storage {
  bool float32 = false;  // IEEE binary32 on disk instead of binary64
  int deflate = 0;       // zlib level 1-9 after the byte shuffle; 0: stored as is
  // >= 0: floats kept to this many decimal places (error below one unit of the last) and
  // packed as integers (scale-offset, lossy), before deflate; no shuffle then: the packed
  // integers have no byte planes to group.
  int decimal_digits = -1;
};

// Whether this HDF5 library can encode and decode deflate and shuffle (Debian's can).
bool compression_available();
// Whether this HDF5 library can encode and decode one filter.
bool filter_available(H5Z_filter_t filter);

// Extendible along axis 0: each row has shape row_dims and is one chunk; 1-D series are
// chunked in blocks of rows, which each append rewrites. Compress only whole-row chunks: a
// compressed chunk rewritten in a file opened per append leaves its old bytes unused there.
void create_rows(hid_t loc, const std::string& path, const std::vector<hsize_t>& row_dims,
                 const Storage& storage = {});
void append_rows(hid_t loc, const std::string& path, hsize_t nrows, const double* data);
void resize_rows(hid_t loc, const std::string& path, hsize_t nrows);

std::vector<hsize_t> dims(hid_t loc, const std::string& path);
// Bytes per value on disk (8: float64, 4: float32).
std::size_t value_size(hid_t loc, const std::string& path);
std::vector<double> read_all(hid_t loc, const std::string& path);
// One row (index along axis 0) of a dataset of rank >= 1.
std::vector<double> read_row(hid_t loc, const std::string& path, hsize_t row);

}  // namespace amoeba::h5
