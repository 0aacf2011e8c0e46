#include "hdf5_handle.hpp"

#include <mutex>
#include <stdexcept>

namespace granmovie::io::detail {
namespace {

// The innermost message of HDF5's error stack: the most specific one.
std::string hdf5_message() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        auto* out = static_cast<std::string*>(data);
        if (n == 0 && e->desc) *out = e->desc;
        return 0;
      },
      &message);
  H5Eclear2(H5E_DEFAULT);
  return message.empty() ? "unknown HDF5 error" : message;
}

}  // namespace

void quiet_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

herr_t check(herr_t status, const std::string& context, const std::string& what) {
  if (status < 0) throw std::runtime_error(context + ": " + what + ": " + hdf5_message());
  return status;
}

hid_t check_id(hid_t id, const std::string& context, const std::string& what) {
  if (id < 0) throw std::runtime_error(context + ": " + what + ": " + hdf5_message());
  return id;
}

Handle file_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Fclose}; }
Handle group_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Gclose}; }
Handle dataset_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Dclose}; }
Handle space_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Sclose}; }
Handle type_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Tclose}; }
Handle attribute_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Aclose}; }
Handle plist_handle(hid_t id, const std::string& c, const std::string& w) { return {check_id(id, c, w), H5Pclose}; }

Handle string_type(const std::string& context) {
  Handle t = type_handle(H5Tcopy(H5T_C_S1), context, "string type");
  check(H5Tset_size(t, H5T_VARIABLE), context, "string type");
  check(H5Tset_cset(t, H5T_CSET_UTF8), context, "string type");
  return t;
}

}  // namespace granmovie::io::detail

// --- typed helpers (hdf5_file.hpp) ---------------------------------------------

#include "hdf5_file.hpp"

namespace granmovie::io::detail {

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

std::vector<std::string> read_strings(hid_t parent, const std::string& name, const std::string& context) {
  const auto dims = dataset_dims(parent, name, context);
  Handle set = dataset_handle(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), context, "open " + name);
  Handle type = string_type(context);
  std::vector<char*> pointers(dims.empty() ? 0 : dims[0], nullptr);
  std::vector<std::string> out;
  if (pointers.empty()) return out;
  check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), context, "read " + name);
  for (char* p : pointers) out.emplace_back(p ? p : "");
  Handle space = space_handle(H5Dget_space(set), context, name);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, pointers.data());
  return out;
}

std::string read_string_attribute(hid_t object, const std::string& name, const std::string& context) {
  Handle attr = attribute_handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), context, "attribute " + name);
  Handle type = string_type(context);
  char* pointer = nullptr;
  check(H5Aread(attr, type, &pointer), context, "read attribute " + name);
  std::string value = pointer ? pointer : "";
  H5free_memory(pointer);
  return value;
}

long long read_integer_attribute(hid_t object, const std::string& name, const std::string& context) {
  Handle attr = attribute_handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), context, "attribute " + name);
  std::int64_t value = 0;
  check(H5Aread(attr, H5T_NATIVE_INT64, &value), context, "read attribute " + name);
  return value;
}

}  // namespace granmovie::io::detail
