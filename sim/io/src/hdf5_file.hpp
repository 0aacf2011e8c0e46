#pragma once
// Small typed helpers over the HDF5 C API: groups, whole datasets and
// attributes written and read in one call each. Private to granmovie::io.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hdf5_handle.hpp"

namespace granmovie::io::detail {

template <class T> hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }

// A new HDF5 file at `path` (truncated if there was one), with the header
// every file of the program starts with: the attributes format, format_version
// and program_version.
Handle create_file(const std::filesystem::path& path, const std::string& format, long long format_version,
                   const std::string& context);

Handle make_group(hid_t parent, const std::string& name, const std::string& context);

template <class T>
void write_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, const std::vector<T>& data,
                   const std::string& context) {
  Handle space = space_handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), context, name);
  Handle set = dataset_handle(
      H5Dcreate2(parent, name.c_str(), native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), context,
      "create " + name);
  if (!data.empty()) check(H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), context, "write " + name);
}

// A dataset of `dims` whose values read `fill` until written (HDF5's fill
// value), to be written row by row (rows along the first dimension) with
// write_row: a table of every run of a sweep never held whole in memory.
template <class T>
Handle create_filled_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims, T fill,
                             const std::string& context) {
  Handle space = space_handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), context, name);
  Handle plist = plist_handle(H5Pcreate(H5P_DATASET_CREATE), context, name);
  check(H5Pset_fill_value(plist, native_type<T>(), &fill), context, "fill value of " + name);
  return dataset_handle(H5Dcreate2(parent, name.c_str(), native_type<T>(), space, H5P_DEFAULT, plist, H5P_DEFAULT),
                        context, "create " + name);
}

// Row `row` of a dataset of `dims` (its first dimension's index): data holds
// the product of the other dimensions' values.
template <class T>
void write_row(hid_t set, const std::vector<hsize_t>& dims, hsize_t row, const std::vector<T>& data,
               const std::string& name, const std::string& context) {
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = row;
  count[0] = 1;
  Handle file_space = space_handle(H5Dget_space(set), context, name);
  check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), context,
        "select a row of " + name);
  Handle memory = space_handle(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), context, name);
  check(H5Dwrite(set, native_type<T>(), memory, file_space, H5P_DEFAULT, data.data()), context, "write a row of " + name);
}

void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& values, const std::string& context);
void write_attribute(hid_t object, const std::string& name, const std::string& value, const std::string& context);
void write_attribute(hid_t object, const std::string& name, long long value, const std::string& context);
void write_attribute(hid_t object, const std::string& name, double value, const std::string& context);

bool exists(hid_t parent, const std::string& path);
std::vector<hsize_t> dataset_dims(hid_t parent, const std::string& name, const std::string& context);

// Throws IoError unless the dataset's shape is `expected` ("[a, b]" in the message).
void expect_dims(hid_t parent, const std::string& name, const std::vector<hsize_t>& expected, const std::string& context);
// The number of values of a shape; IoError when it does not fit in 64 bits
// (a damaged file's dimensions, whose product would wrap around).
hsize_t value_count(const std::vector<hsize_t>& dims, const std::string& name, const std::string& context);
// Throws IoError when the dataset's `count` values claim more bytes than the
// file stores for it, at `value_size` bytes each (what the reader allocates)
// or at the size of the dataset's stored type (what HDF5 reads; HDF5 1.10
// trusts a chunk's claimed size and reads past a shorter one). A damaged file
// must make a reader allocate or read no more than it holds.
void expect_stored(hid_t dataset, const std::string& name, hsize_t count, std::size_t value_size,
                   const std::string& context);

// A whole dataset of the given shape (IoError for any other shape).
template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& expected,
                            const std::string& context) {
  expect_dims(parent, name, expected, context);
  const hsize_t count = value_count(expected, name, context);
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  expect_stored(set, name, count, sizeof(T), context);
  std::vector<T> data(count);
  if (count > 0) check(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), context, "read " + name);
  return data;
}

// A one-dimensional string dataset of `count` entries.
std::vector<std::string> read_strings(hid_t parent, const std::string& name, hsize_t count, const std::string& context);
// A scalar attribute (IoError unless it holds exactly one value).
std::string read_string_attribute(hid_t object, const std::string& name, const std::string& context);
long long read_integer_attribute(hid_t object, const std::string& name, const std::string& context);
double read_double_attribute(hid_t object, const std::string& name, const std::string& context);

}  // namespace granmovie::io::detail
