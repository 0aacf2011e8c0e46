#include "hdf5_handle.hpp"

#include <mutex>
#include <string>

#include "granmovie/io/error.hpp"

namespace granmovie::io::detail {
namespace {

// The innermost message of HDF5's error stack (the most specific one), and
// the system's reason where a level of the stack reports one: HDF5's file
// driver writes "errno = 28, error message = 'No space left on device'",
// which is what a user needs to read, several levels away from the top.
struct Hdf5Message {
  std::string text, reason;  // the message (with the reason, if any), and the reason alone
};
Hdf5Message hdf5_message() {
  struct Found {
    std::string message, reason;
  } found;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        auto* out = static_cast<Found*>(data);
        if (!e->desc) return 0;
        const std::string desc = e->desc;
        if (n == 0) out->message = desc;
        const std::string key = "error message = '";
        if (const auto at = desc.find(key); at != std::string::npos && out->reason.empty()) {
          const auto from = at + key.size(), to = desc.find('\'', from);
          if (to != std::string::npos) out->reason = desc.substr(from, to - from);
        }
        return 0;
      },
      &found);
  H5Eclear2(H5E_DEFAULT);
  std::string message = found.message.empty() ? "unknown HDF5 error" : found.message;
  if (!found.reason.empty() && message.find(found.reason) == std::string::npos) message += " (" + found.reason + ")";
  return {message, found.reason};
}

[[noreturn]] void fail(const std::string& context, const std::string& what) {
  const Hdf5Message m = hdf5_message();
  throw IoError(context + ": " + what + ": " + m.text, m.reason);
}

}  // namespace

void quiet_errors() {
  static std::once_flag once;
  std::call_once(once, [] {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

herr_t check(herr_t status, const std::string& context, const std::string& what) {
  if (status < 0) fail(context, what);
  return status;
}

hid_t check_id(hid_t id, const std::string& context, const std::string& what) {
  if (id < 0) fail(context, what);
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
