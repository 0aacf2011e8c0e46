#pragma once
// Small typed helpers over the HDF5 C API: groups, whole datasets and
// attributes written and read in one call each. Private to granmovie::io.

#include <cstdint>
#include <string>
#include <vector>

#include "hdf5_handle.hpp"

namespace granmovie::io::detail {

template <class T> hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }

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

void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& values, const std::string& context);
void write_attribute(hid_t object, const std::string& name, const std::string& value, const std::string& context);
void write_attribute(hid_t object, const std::string& name, long long value, const std::string& context);
void write_attribute(hid_t object, const std::string& name, double value, const std::string& context);

bool exists(hid_t parent, const std::string& path);
std::vector<hsize_t> dataset_dims(hid_t parent, const std::string& name, const std::string& context);

// Throws IoError unless the dataset's shape is `expected` ("[a, b]" in the message).
void expect_dims(hid_t parent, const std::string& name, const std::vector<hsize_t>& expected, const std::string& context);
// Throws IoError when the dataset claims more bytes than the file stores for
// it: a damaged file must not make a reader allocate what it claims.
void expect_stored(hid_t dataset, const std::string& name, hsize_t bytes, const std::string& context);

// A whole dataset of the given shape (IoError for any other shape).
template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& expected,
                            const std::string& context) {
  expect_dims(parent, name, expected, context);
  hsize_t count = 1;
  for (auto d : expected) count *= d;
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  expect_stored(set, name, count * sizeof(T), context);
  std::vector<T> data(count);
  if (count > 0) check(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), context, "read " + name);
  return data;
}

// A one-dimensional string dataset of `count` entries.
std::vector<std::string> read_strings(hid_t parent, const std::string& name, hsize_t count, const std::string& context);
std::string read_string_attribute(hid_t object, const std::string& name, const std::string& context);
long long read_integer_attribute(hid_t object, const std::string& name, const std::string& context);
double read_double_attribute(hid_t object, const std::string& name, const std::string& context);

}  // namespace granmovie::io::detail
