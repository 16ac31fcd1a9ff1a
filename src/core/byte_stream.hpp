#pragma once
// A binary writer and reader of plain values, vectors of them and strings, in the machine's
// byte order (little-endian on every machine the project builds for): the one text behind
// the coupled run's checkpoint and the sphere system's saved state.  Each size is written
// as a u64 before its elements.  The reader checks every size against the bytes left, so a
// truncated or damaged string throws InputError instead of reading past its end.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/errors.hpp"

namespace hgmf {

class ByteWriter {
 public:
  template <class T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(static_cast<std::uint64_t>(values.size()));
    if (values.empty()) return;  // data() may be null
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void str(const std::string& text) {
    pod(static_cast<std::uint64_t>(text.size()));
    bytes_.append(text);
  }
  [[nodiscard]] const std::string& bytes() const noexcept { return bytes_; }
  [[nodiscard]] std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  /// `what` names the bytes in the error ("the checkpoint is truncated or damaged ...").
  explicit ByteReader(const std::string& bytes, std::string what = "checkpoint")
      : bytes_(bytes), what_(std::move(what)) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > bytes_.size()) fail();
    need(n * sizeof(T));
    std::vector<T> values(n);
    // memcpy's pointers must not be null even for 0 bytes (UBSan, found by fuzzing).
    if (n > 0) std::memcpy(values.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string text = bytes_.substr(at_, n);
    at_ += n;
    return text;
  }
  [[nodiscard]] bool at_end() const noexcept { return at_ == bytes_.size(); }
  [[nodiscard]] std::size_t position() const noexcept { return at_; }

 private:
  void need(const std::size_t n) const {
    if (n > bytes_.size() - at_) fail();
  }
  [[noreturn]] void fail() const {
    throw InputError("the " + what_ + " is truncated or damaged (its sizes do not add up)");
  }
  const std::string& bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace hgmf
