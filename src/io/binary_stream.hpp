// Minimal binary serialisation of plain values and vectors of trivially copyable types,
// used by checkpoints. Reading past the end throws demdfn::Error instead of reading garbage.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace demdfn {

class BinaryWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T, class Allocator>
  void vector(const std::vector<T, Allocator>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value<std::uint64_t>(v.size());
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  void string(const std::string& s) {
    value<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  const std::vector<unsigned char>& bytes() const { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

class BinaryReader {
 public:
  BinaryReader(const unsigned char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::is_same_v<T, bool>) {
      const auto byte = value<std::uint8_t>();  // any other byte is no bool
      if (byte > 1)
        throw Error("checkpoint: truncated or corrupt data (a flag is neither 0 nor 1)");
      return byte == 1;
    } else {
      T v;
      take(&v, sizeof(T));
      return v;
    }
  }
  template <class T>
  void value(T& v) {
    v = value<T>();
  }
  template <class T, class Allocator>
  void vector(std::vector<T, Allocator>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = value<std::uint64_t>();
    if (n > (size_ - pos_) / (sizeof(T) > 0 ? sizeof(T) : 1))
      throw Error("checkpoint: truncated or corrupt data (array longer than the file)");
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  void string(std::string& s) {
    const auto n = value<std::uint64_t>();
    if (n > size_ - pos_) throw Error("checkpoint: truncated or corrupt data (string)");
    s.assign(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
  }
  // A count of items that take at least `min_bytes_each` bytes each: refused when the rest
  // of the data cannot hold that many (before anything is allocated for them).
  std::size_t count(std::size_t min_bytes_each) {
    const auto n = value<std::uint64_t>();
    if (n > (size_ - pos_) / (min_bytes_each > 0 ? min_bytes_each : 1))
      throw Error("checkpoint: truncated or corrupt data (a count longer than the file)");
    return static_cast<std::size_t>(n);
  }
  bool at_end() const { return pos_ == size_; }

 private:
  void take(void* out, std::size_t n) {
    if (n == 0) return;  // (an empty vector's data() may be null)
    if (n > size_ - pos_) throw Error("checkpoint: truncated or corrupt data");
    std::memcpy(out, data_ + pos_, n);
    pos_ += n;
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace demdfn
