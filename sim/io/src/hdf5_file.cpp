#include "hdf5_file.hpp"

#include <algorithm>
#include <limits>

#include "granmovie/files/output_files.hpp"
#include "granmovie/io/error.hpp"
#include "granmovie/io/run_writer.hpp"

namespace granmovie::io::detail {

Handle create_file(const std::filesystem::path& path, const std::string& format, long long format_version,
                   const std::string& context) {
  // A new file (H5F_ACC_EXCL opens with O_CREAT | O_EXCL, which never
  // follows a link): whatever was at the name is unlinked first, never
  // truncated through (granmovie/files/output_files.hpp).
  try {
    files::clear_for_new_file(path);
  } catch (const files::FileError& e) {
    throw IoError(context + ": " + e.what());
  }
  Handle file = file_handle(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), context,
                            "cannot create " + path.string());
  write_attribute(file, "format", format, context);
  write_attribute(file, "format_version", format_version, context);
  write_attribute(file, "program_version", program_version(), context);
  return file;
}

Handle make_group(hid_t parent, const std::string& name, const std::string& context) {
  return group_handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), context,
                      "create group " + name);
}

void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& values,
                   const std::string& context) {
  Handle type = string_type(context);
  const hsize_t dims[1] = {values.size()};
  Handle space = space_handle(H5Screate_simple(1, dims, nullptr), context, name);
  Handle set = dataset_handle(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              context, "create " + name);
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  if (!pointers.empty()) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), context, "write " + name);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value, const std::string& context) {
  Handle type = string_type(context);
  Handle space = space_handle(H5Screate(H5S_SCALAR), context, name);
  Handle attr = attribute_handle(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), context,
                                 "create attribute " + name);
  const char* pointer = value.c_str();
  check(H5Awrite(attr, type, &pointer), context, "write attribute " + name);
}

namespace {
template <class T>
void write_scalar_attribute(hid_t object, const std::string& name, T value, hid_t type, const std::string& context) {
  Handle space = space_handle(H5Screate(H5S_SCALAR), context, name);
  Handle attr = attribute_handle(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), context,
                                 "create attribute " + name);
  check(H5Awrite(attr, type, &value), context, "write attribute " + name);
}
}  // namespace

void write_attribute(hid_t object, const std::string& name, long long value, const std::string& context) {
  write_scalar_attribute(object, name, static_cast<std::int64_t>(value), H5T_NATIVE_INT64, context);
}

void write_attribute(hid_t object, const std::string& name, double value, const std::string& context) {
  write_scalar_attribute(object, name, value, H5T_NATIVE_DOUBLE, context);
}

bool exists(hid_t parent, const std::string& path) {
  // Check each link along the path, as H5Lexists requires.
  std::size_t start = 0;
  while (true) {
    const auto slash = path.find('/', start);
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(parent, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

std::vector<hsize_t> dataset_dims(hid_t parent, const std::string& name, const std::string& context) {
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  Handle space = space_handle(H5Dget_space(set), context, name);
  const int rank = check(H5Sget_simple_extent_ndims(space), context, name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), context, name);
  return dims;
}

namespace {
std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string text = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) text += (k ? ", " : "") + std::to_string(dims[k]);
  return text + "]";
}
}  // namespace

void expect_dims(hid_t parent, const std::string& name, const std::vector<hsize_t>& expected, const std::string& context) {
  if (!exists(parent, name)) throw IoError(context + ": " + name + " is missing");
  const auto dims = dataset_dims(parent, name, context);
  if (dims != expected)
    throw IoError(context + ": " + name + " has shape " + shape_text(dims) + ", expected " + shape_text(expected));
}

hsize_t value_count(const std::vector<hsize_t>& dims, const std::string& name, const std::string& context) {
  hsize_t count = 1;
  for (const hsize_t d : dims) {
    if (d != 0 && count > std::numeric_limits<hsize_t>::max() / d)
      throw IoError(context + ": " + name + " has shape " + shape_text(dims) + ", more values than can be counted (a damaged file)");
    count *= d;
  }
  return count;
}

void expect_stored(hid_t dataset, const std::string& name, hsize_t count, std::size_t value_size,
                   const std::string& context) {
  Handle type = type_handle(H5Dget_type(dataset), context, name);
  const std::size_t size = std::max(value_size, H5Tget_size(type));
  const hsize_t stored = H5Dget_storage_size(dataset);
  // Divided rather than multiplied, so that a huge count cannot wrap around.
  if (size == 0 || count > stored / size)
    throw IoError(context + ": " + name + " claims " + std::to_string(count) + " values of " + std::to_string(size) +
                  " bytes but the file stores " + std::to_string(stored) + " bytes (a damaged file)");
}

std::vector<std::string> read_strings(hid_t parent, const std::string& name, hsize_t count, const std::string& context) {
  expect_dims(parent, name, {count}, context);
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  Handle type = string_type(context);
  std::vector<char*> pointers(count, nullptr);
  std::vector<std::string> out;
  if (pointers.empty()) return out;
  check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), context, "read " + name);
  for (char* p : pointers) out.emplace_back(p ? p : "");
  Handle space = space_handle(H5Dget_space(set), context, name);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, pointers.data());
  return out;
}

namespace {
// The readers below read one value into one variable, and HDF5 1.10 trusts a
// damaged attribute, so two things are checked before H5Aread:
// - it holds one value: H5Aread writes as many as the attribute's dataspace
//   holds, and a damaged file may claim any number;
// - the file stores that value whole: H5Aread copies one value's size as
//   stored (for a variable-length string, a 4-byte length and a global heap ID
//   of an address and a 4-byte index) from the attribute's data, however
//   short the file made it.
void expect_one_value(hid_t attr, const std::string& name, const std::string& context) {
  Handle space = space_handle(H5Aget_space(attr), context, "attribute " + name);
  const hssize_t values = H5Sget_simple_extent_npoints(space);
  if (values != 1)
    throw IoError(context + ": attribute " + name + " holds " + std::to_string(values) + " values, expected one");
  Handle type = type_handle(H5Aget_type(attr), context, "attribute " + name);
  std::size_t stored = H5Tget_size(type);
  if (H5Tis_variable_str(type) > 0) {
    Handle file = file_handle(H5Iget_file_id(attr), context, "attribute " + name);
    Handle plist = plist_handle(H5Fget_create_plist(file), context, "attribute " + name);
    std::size_t address_size = 0, length_size = 0;
    check(H5Pget_sizes(plist, &address_size, &length_size), context, "attribute " + name);
    stored = 4 + address_size + 4;
  }
  if (H5Aget_storage_size(attr) < stored)
    throw IoError(context + ": attribute " + name + " stores " + std::to_string(H5Aget_storage_size(attr)) +
                  " bytes, less than its one value (a damaged file)");
}
}  // namespace

std::string read_string_attribute(hid_t object, const std::string& name, const std::string& context) {
  Handle attr = attribute_handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), context, "attribute " + name);
  expect_one_value(attr, name, context);
  Handle type = string_type(context);
  char* pointer = nullptr;
  check(H5Aread(attr, type, &pointer), context, "read attribute " + name);
  std::string value = pointer ? pointer : "";
  H5free_memory(pointer);
  return value;
}

long long read_integer_attribute(hid_t object, const std::string& name, const std::string& context) {
  Handle attr = attribute_handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), context, "attribute " + name);
  expect_one_value(attr, name, context);
  std::int64_t value = 0;
  check(H5Aread(attr, H5T_NATIVE_INT64, &value), context, "read attribute " + name);
  return value;
}

double read_double_attribute(hid_t object, const std::string& name, const std::string& context) {
  Handle attr = attribute_handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), context, "attribute " + name);
  double value = 0;
  check(H5Aread(attr, H5T_NATIVE_DOUBLE, &value), context, "read attribute " + name);
  return value;
}

}  // namespace granmovie::io::detail
