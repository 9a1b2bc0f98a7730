#pragma once
// The two kinds of failure the command line distinguishes (exit status 2 and 1).
#include <stdexcept>
#include <string>

namespace icesim::core {

// Invalid input: a bad file, key, value or flag. The message already names the place
// (file:line:column: key.path: what was expected, got what). The command exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A run that could not complete: divergence, a non-finite state, an integrator failure, an I/O
// failure while writing results. The command exits with status 1.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace icesim::core
