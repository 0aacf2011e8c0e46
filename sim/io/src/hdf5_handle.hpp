#pragma once
// RAII over HDF5's C identifiers, and error checks that turn a failed call into
// an exception carrying HDF5's own message. Private to granmovie::io.

#include <hdf5.h>

#include <string>
#include <vector>

namespace granmovie::io::detail {

// One identifier and the function that closes it. Never throws on close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      closer_ = other.closer_;
      other.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  ~Handle() { reset(); }
  // A close that fails (a file whose last flush hit a full disk) leaves the
  // identifier half closed; it is let go (see quiet_errors()).
  void reset() noexcept {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Forgets the identifier without closing it (a file left as its last flush wrote it).
  void release() noexcept { id_ = H5I_INVALID_HID; }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Once per process, before any other HDF5 call: silences HDF5's automatic
// error printing (errors are reported by exceptions), and keeps HDF5 from
// closing what is still open at exit. Every file is closed explicitly; the
// only ones left are files whose close failed, and closing those again at exit
// crashes HDF5 1.10 (a full disk made a run end in a segfault).
void quiet_errors();
// Throws IoError("<context>: <what>: <HDF5 message>") when status < 0.
herr_t check(herr_t status, const std::string& context, const std::string& what);
hid_t check_id(hid_t id, const std::string& context, const std::string& what);

Handle file_handle(hid_t id, const std::string& context, const std::string& what);
Handle group_handle(hid_t id, const std::string& context, const std::string& what);
Handle dataset_handle(hid_t id, const std::string& context, const std::string& what);
Handle space_handle(hid_t id, const std::string& context, const std::string& what);
Handle type_handle(hid_t id, const std::string& context, const std::string& what);
Handle attribute_handle(hid_t id, const std::string& context, const std::string& what);
Handle plist_handle(hid_t id, const std::string& context, const std::string& what);

// A variable-length UTF-8 string type.
Handle string_type(const std::string& context);

}  // namespace granmovie::io::detail
