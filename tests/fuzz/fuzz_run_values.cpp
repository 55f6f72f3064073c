// libFuzzer: run files that are valid HDF5 (written by the HDF5 library, every checksum right)
// but wrong in what they hold, as `amoeba analyze` reads them. Byte-level mutation of a run.h5
// mostly breaks a checksum and is refused before any value is read; here the input is an edit
// script applied to a seed run file (tests/fuzz/corpus/run_file/): values set to NaN, infinities
// or extremes, datasets truncated, dropped, reshaped, reordered or stored as float32 or
// scale-offset, attributes changed or removed. Every input must end in a result or in
// InputError / h5::Error (both exit 2 in the CLI).
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "fuzz_input.hpp"
#include "input/input_error.hpp"
#include "io/h5.hpp"

namespace {

namespace h5 = amoeba::h5;

struct Dataset {
  std::string path;
  std::vector<hsize_t> dims;
  std::vector<double> values;
  h5::Storage storage;
};

struct Attribute {
  std::string object, name;
  enum class Kind { text, real, integer } kind = Kind::text;
  std::string text;
  double real = 0;
  std::int64_t integer = 0;
};

struct RunFile {
  std::vector<std::string> groups;  // in creation order, parents first
  std::vector<Dataset> datasets;
  std::vector<Attribute> attributes;
};

herr_t collect_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

void read_attributes(hid_t obj, const std::string& object, RunFile& file) {
  std::vector<std::string> names;
  hsize_t at = 0;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &at, collect_name, &names);
  for (const auto& name : names) {
    const h5::Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
    const h5::Handle type(H5Aget_type(a.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.get());
    Attribute attr;
    attr.object = object;
    attr.name = name;
    if (cls == H5T_STRING) {
      attr.text = h5::read_attr_string(obj, name);
    } else if (cls == H5T_INTEGER) {
      attr.kind = Attribute::Kind::integer;
      attr.integer = h5::read_attr_int(obj, name);
    } else {
      attr.kind = Attribute::Kind::real;
      attr.real = h5::read_attr_double(obj, name);
    }
    file.attributes.push_back(attr);
  }
}

void read_group(hid_t loc, const std::string& path, RunFile& file) {
  const h5::Handle group = h5::open_group(loc, path.empty() ? "/" : path);
  read_attributes(group.get(), path.empty() ? "/" : path, file);
  H5G_info_t info;
  H5Gget_info(group.get(), &info);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256] = {};
    H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                       H5P_DEFAULT);
    const std::string child = path + "/" + name;
    const hid_t obj = H5Oopen(loc, child.c_str(), H5P_DEFAULT);
    const H5I_type_t type = H5Iget_type(obj);
    H5Oclose(obj);
    if (type == H5I_GROUP) {
      file.groups.push_back(child);
      read_group(loc, child, file);
    } else if (type == H5I_DATASET) {
      file.datasets.push_back({child, h5::dims(loc, child), h5::read_all(loc, child), {}});
    }
  }
}

std::vector<RunFile> load_seeds() {
  std::vector<RunFile> seeds;
  for (const char* name : {"tiny.h5", "two_snapshots.h5"}) {
    const std::string path = std::string(AMOEBA_FUZZ_SEEDS) + "/" + name;
    const h5::Handle f = h5::open_file(path, h5::Mode::read);
    RunFile file;
    read_group(f.get(), "", file);
    seeds.push_back(std::move(file));
  }
  return seeds;
}

void write(const RunFile& file, const std::string& path) {
  const h5::Handle f = h5::create_file(path, 0);
  for (const auto& g : file.groups) h5::require_group(f.get(), g);
  for (const auto& d : file.datasets) {
    if (d.dims.empty()) continue;
    const std::vector<hsize_t> row(d.dims.begin() + 1, d.dims.end());
    h5::create_rows(f.get(), d.path, row, d.storage);
    if (d.dims[0] > 0) h5::append_rows(f.get(), d.path, d.dims[0], d.values.data());
  }
  for (const auto& a : file.attributes) {
    if (a.object != "/" && !h5::exists(f.get(), a.object)) continue;
    const h5::Handle obj(H5Oopen(f.get(), a.object.c_str(), H5P_DEFAULT), H5Oclose);
    switch (a.kind) {
      case Attribute::Kind::text:
        h5::write_attr(obj.get(), a.name, a.text);
        break;
      case Attribute::Kind::real:
        h5::write_attr(obj.get(), a.name, a.real);
        break;
      case Attribute::Kind::integer:
        h5::write_attr(obj.get(), a.name, a.integer);
        break;
    }
  }
}

// Reads the edit script a byte at a time (zeros once it is spent).
struct Script {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool more() const { return at < size; }
  unsigned byte() { return at < size ? data[at++] : 0u; }
  unsigned word() {
    const unsigned low = byte();  // in this order on every compiler: a seed means one script
    return low | (byte() << 8);
  }
};

double special(unsigned k) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                                  inf,
                                  -inf,
                                  0.0,
                                  -0.0,
                                  1.0,
                                  -1.0,
                                  0.5,
                                  1e-310,
                                  1e6,
                                  -1e6,
                                  1e300,
                                  -1e300,
                                  std::numeric_limits<double>::max(),
                                  std::numeric_limits<double>::lowest(),
                                  9007199254740993.0,
                                  -2147483649.0,
                                  4294967296.0};
  return values[k % std::size(values)];
}

std::size_t rows_of(const Dataset& d) {
  return d.dims.empty() ? 0 : d.dims[0];
}
std::size_t row_size(const Dataset& d) {
  return std::accumulate(d.dims.begin() + (d.dims.empty() ? 0 : 1), d.dims.end(), std::size_t{1},
                         std::multiplies<>());
}

void apply(Script& s, RunFile& file) {
  auto& ds = file.datasets;
  auto& as = file.attributes;
  const unsigned op = s.byte() % 11;
  if (op <= 4 || op == 9 || op == 10) {
    if (ds.empty()) return;
    Dataset& d = ds[s.byte() % ds.size()];
    const std::size_t n = d.values.size();
    switch (op) {
      case 0:  // one value
        if (n) d.values[s.word() % n] = special(s.byte());
        break;
      case 1:  // every value scaled, or one value everywhere
        if (const double v = special(s.byte()); s.byte() & 1)
          for (double& x : d.values) x *= v;
        else
          for (double& x : d.values) x = v;
        break;
      case 2: {  // fewer rows
        const std::size_t keep = rows_of(d) ? s.byte() % (rows_of(d) + 1) : 0;
        d.values.resize(keep * row_size(d));
        if (!d.dims.empty()) d.dims[0] = keep;
        break;
      }
      case 3:  // no such dataset
        ds.erase(ds.begin() + (&d - ds.data()));
        break;
      case 4: {  // the same values in another shape
        if (d.dims.size() == 3 && (s.byte() & 1)) {
          std::swap(d.dims[1], d.dims[2]);
          if (s.byte() & 1) d.dims = {d.dims[0] * d.dims[1], d.dims[2]};
        } else if (n) {
          d.dims = {n};
        }
        break;
      }
      case 9: {  // two rows swapped, or one repeated over the next
        const std::size_t r = rows_of(d);
        if (r < 2) break;
        const std::size_t i = s.byte() % r, j = s.byte() % r, w = row_size(d);
        const bool copy = s.byte() & 1;
        for (std::size_t k = 0; k < w; ++k) {
          if (copy)
            d.values[j * w + k] = d.values[i * w + k];
          else
            std::swap(d.values[i * w + k], d.values[j * w + k]);
        }
        break;
      }
      case 10:  // stored as float32 or packed to a few decimal places
        if (s.byte() & 1)
          d.storage.float32 = true;
        else
          d.storage.decimal_digits = static_cast<int>(s.byte() % 8);
        break;
    }
    return;
  }
  if (as.empty()) return;
  Attribute& a = as[s.byte() % as.size()];
  switch (op) {
    case 5:  // a number changed (a text attribute becomes a number)
      if (a.kind == Attribute::Kind::integer && (s.byte() & 1)) {
        a.integer = static_cast<std::int64_t>(s.word()) - 32768;
      } else {
        a.kind = Attribute::Kind::real;
        a.real = special(s.byte());
      }
      break;
    case 6: {  // a text changed: one byte, cut short, or emptied
      if (a.kind != Attribute::Kind::text) {
        a.kind = Attribute::Kind::text;
        a.text = "1";
      }
      const unsigned how = s.byte() % 3;
      if (how == 0 && !a.text.empty())
        a.text[s.word() % a.text.size()] = static_cast<char>(s.byte());
      else if (how == 1 && !a.text.empty())
        a.text.resize(s.word() % a.text.size());
      else
        a.text.clear();
      break;
    }
    case 7:  // no such attribute
      as.erase(as.begin() + (&a - as.data()));
      break;
    case 8:  // a number-valued text attribute turned into an integer
      a.kind = Attribute::Kind::integer;
      a.integer = static_cast<std::int64_t>(s.word());
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<RunFile> seeds = load_seeds();
  Script script{data, size};
  RunFile file = seeds[script.byte() % seeds.size()];
  for (int edits = 0; script.more() && edits < 16; ++edits) apply(script, file);
  const std::string path = (amoeba::fuzz::scratch_dir() / "run.h5").string();
  try {
    write(file, path);
  } catch (const h5::Error&) {
    return 0;  // a file HDF5 itself will not write (e.g. a filter that refuses the values)
  }
  try {
    (void)amoeba::analysis::analyze_run(path, amoeba::analysis::Thresholds{}).to_json().dump();
  } catch (const amoeba::InputError&) {
  } catch (const h5::Error&) {
  }
  return 0;
}
