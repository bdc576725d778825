// Errors that reach the user. Every message is one line that says what was wrong and where.
#pragma once

#include <stdexcept>
#include <string>

namespace airclay {

// Bad input (a file that cannot be read, a value out of range): exit status 1 at the CLI.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad usage (unknown option, malformed argument): exit status 2 at the CLI.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace airclay
