// FNV-1a over raw bytes: a state fingerprint for determinism tests and checkpoints.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace demdfn {

class Fnv1a {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) {
      value_ ^= p[k];
      value_ *= 0x100000001b3ULL;
    }
  }
  template <class T, class Allocator>
  void add(const std::vector<T, Allocator>& v) {
    add_bytes(v.data(), v.size() * sizeof(T));
  }
  template <class T>
  void add_value(const T& v) {
    add_bytes(&v, sizeof(T));
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ULL;
};

}  // namespace demdfn
