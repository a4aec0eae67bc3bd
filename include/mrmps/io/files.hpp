#pragma once
/// @file files.hpp
/// Files replaced as a whole: written completely under a temporary name, checked, flushed to
/// the disk and renamed, so that a file is either its old or its new version, never a part.
#include <string>

namespace mrmps {

/// Rename `tmp` to `path` atomically (same file system); throws RunError naming both and the
/// system's reason.
void commit_file(const std::string& tmp, const std::string& path);

/// Write `text` to `path` through `path`.tmp: every byte written, fsync, close, rename. Throws
/// RunError naming the file and the system's reason (the .tmp is removed; `path` is untouched).
void write_text_file(const std::string& path, const std::string& text);

/// Rewrite a small file in place (no new name, no new disk block: pwrite over its first bytes,
/// then truncate): the fallback for OUTDIR/status when the disk is full. Throws RunError.
void overwrite_small_file(const std::string& path, const std::string& text);

/// Throw RunError ("cannot write PATH: No space left on device ...") when the file system of
/// `path` has less than `bytes` free: checked before an HDF5 file is written, since a parallel
/// HDF5 file that fails half-way cannot be closed cleanly.
void require_space(const std::string& path, double bytes);

/// fsync the file at `path` (after another library wrote and closed it). Throws RunError.
void sync_file(const std::string& path);

}  // namespace mrmps
