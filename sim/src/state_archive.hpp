#pragma once
// StateArchive: the bytes of a simulation's state, for checkpoints. Plain
// values and arrays of them, in the machine's own layout (a checkpoint is
// resumed by the same program on the same kind of machine; the file around it
// names the program version). Reading checks every length against what is
// left, so a damaged state is a SimulationError, never a wild read.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "granmovie/sim/error.hpp"

namespace granmovie::sim {

class StateWriter {
 public:
  // Room for `bytes` at once: growing a state of many MB by doubling costs
  // copies and page faults (the page faults dominate on virtual machines).
  void reserve(std::size_t bytes) { bytes_.reserve(bytes); }
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(static_cast<std::uint64_t>(values.size()));
    const auto* p = reinterpret_cast<const std::byte*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size() * sizeof(T));
  }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    bytes_.insert(bytes_.end(), p, p + text.size());
  }
  std::vector<std::byte> take() { return std::move(bytes_); }

 private:
  std::vector<std::byte> bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::vector<std::byte>& bytes) : bytes_(bytes) {}

  template <class T>
  void get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
  }
  template <class T>
  void get(std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t count = 0;
    get(count);
    if (count > (bytes_.size() - at_) / sizeof(T)) fail();
    values.resize(count);
    // An empty vector's data() may be null, which memcpy must never be given.
    if (count > 0) std::memcpy(values.data(), bytes_.data() + at_, count * sizeof(T));
    at_ += count * sizeof(T);
  }
  void get(std::string& text) {
    std::uint64_t count = 0;
    get(count);
    need(count);
    text.assign(reinterpret_cast<const char*>(bytes_.data() + at_), count);
    at_ += count;
  }
  template <class T>
  T get() {
    T value{};
    get(value);
    return value;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (n > bytes_.size() - at_) fail();
  }
  [[noreturn]] static void fail() { throw SimulationError("checkpoint: the simulation state is truncated or damaged"); }
  const std::vector<std::byte>& bytes_;
  std::size_t at_ = 0;
};

}  // namespace granmovie::sim
