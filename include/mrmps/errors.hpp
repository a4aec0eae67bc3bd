#pragma once
/// @file errors.hpp
/// The two ways a run stops early (exit codes in docs/output.md).
#include <stdexcept>

namespace mrmps {

/// Bad input (exit 2): the message names the key and where it came from (file and line).
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run that cannot go on (exit 3): a particle left the domain, a solve failed, a write failed.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace mrmps
