// The state of a run as bytes, for checkpoints: StateWriter appends values to a byte string,
// StateReader takes them back in the same order. Values are stored as their bytes (the
// machine's representation: a checkpoint is read back by the same build on the same kind of
// machine, which the application checks by the engine version), so that a run resumed from
// them continues exactly, to the bit.
#pragma once

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sim/Types.h"

namespace sccmix::sim {

/// Types stored as their bytes: trivially copyable ones, and Eigen's fixed vectors.
template <class T>
struct IsPlainState : std::is_trivially_copyable<T> {};
template <>
struct IsPlainState<Vec3> : std::true_type {};
template <>
struct IsPlainState<Mat3> : std::true_type {};
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(IsPlainState<T>::value, "not a plain value");
    append(&v, sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& v) {
    static_assert(IsPlainState<T>::value, "not a vector of plain values");
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) append(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void put(const std::optional<T>& v) {
    put(static_cast<std::uint8_t>(v.has_value()));
    if (v) put(*v);
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  /// The same as put: one list of io() calls serves to write and to read a state.
  template <class T>
  void io(const T& v) {
    put(v);
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

/// Reads what a StateWriter wrote, in its order; throws std::runtime_error when the bytes end
/// early or a length is implausible (a damaged checkpoint).
class StateReader {
 public:
  explicit StateReader(const std::string& bytes) : bytes_(bytes) {}

  template <class T>
  void get(T& v) {
    static_assert(IsPlainState<T>::value, "not a plain value");
    take(&v, sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& v) {
    static_assert(IsPlainState<T>::value, "not a vector of plain values");
    const std::uint64_t n = length(sizeof(T));
    v.resize(static_cast<std::size_t>(n));
    if (n) take(v.data(), static_cast<std::size_t>(n) * sizeof(T));
  }
  template <class T>
  void get(std::optional<T>& v) {
    std::uint8_t has = 0;
    get(has);
    if (has > 1) throw std::runtime_error("run state damaged (optional flag)");
    if (has) {
      T x{};
      get(x);
      v = x;
    } else {
      v.reset();
    }
  }
  void get(std::string& s) {
    const std::uint64_t n = length(1);
    s.assign(bytes_, pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
  }
  /// The same as get (see StateWriter::io).
  template <class T>
  void io(T& v) {
    get(v);
  }
  bool atEnd() const { return pos_ == bytes_.size(); }

 private:
  std::uint64_t length(std::size_t elementSize) {
    std::uint64_t n = 0;
    get(n);
    if (n > (bytes_.size() - pos_) / elementSize)
      throw std::runtime_error("run state damaged (a length beyond its end)");
    return n;
  }
  void take(void* p, std::size_t n) {
    if (n > bytes_.size() - pos_) throw std::runtime_error("run state truncated");
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace sccmix::sim
