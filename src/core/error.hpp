#pragma once
// Errors that reach the user. Every message names the file, key or variable at fault and
// what would fix it; the driver prints it once and exits non-zero.
#include <stdexcept>
#include <string>

namespace floes {

/// Base of all floes errors that are the user's to fix (bad config, bad input file).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration key is unknown, of the wrong type, out of range or inconsistent.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// An input file is missing, malformed or holds values the model cannot use.
class InputError : public Error {
 public:
  using Error::Error;
};

/// The model state became unphysical (NaN, runaway velocity) and the run stopped.
class InstabilityError : public Error {
 public:
  using Error::Error;
};

}  // namespace floes
