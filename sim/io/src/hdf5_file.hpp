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

template <class T>
std::vector<T> read_dataset(hid_t parent, const std::string& name, const std::string& context) {
  const auto dims = dataset_dims(parent, name, context);
  hsize_t count = 1;
  for (auto d : dims) count *= d;
  std::vector<T> data(count);
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  if (count > 0) check(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), context, "read " + name);
  return data;
}

std::vector<std::string> read_strings(hid_t parent, const std::string& name, const std::string& context);
std::string read_string_attribute(hid_t object, const std::string& name, const std::string& context);
long long read_integer_attribute(hid_t object, const std::string& name, const std::string& context);

}  // namespace granmovie::io::detail
