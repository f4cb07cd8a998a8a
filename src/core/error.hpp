// The one exception type of the library: a message a user can act on.
// The command-line program prints it and exits non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace demdfn {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace demdfn
