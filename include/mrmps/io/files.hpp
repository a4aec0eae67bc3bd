#pragma once
/// @file files.hpp
/// Files replaced as a whole: written under a temporary name and renamed when complete, so a
/// partly written file never replaces a complete one.
#include <string>

namespace mrmps {

/// Rename `tmp` to `path` atomically (same file system); throws RunError on failure.
void commit_file(const std::string& tmp, const std::string& path);

/// Write `text` to `path` through `path`.tmp and a rename; throws RunError on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace mrmps
