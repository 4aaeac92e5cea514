// Small file helpers: whole-file reads and atomic writes.
#pragma once

#include <string>

namespace swarmsense {

// Reads a whole file; throws InputError naming `what` and the path if it cannot.
std::string ReadFileOrThrow(const std::string& path, const std::string& what);

// Writes `content` to `path` atomically: a temporary file beside it, flushed and fsync'ed,
// then renamed over `path`. A reader never sees a half-written file; on error the old file
// stays and std::runtime_error is thrown.
void WriteFileAtomically(const std::string& path, const std::string& content);

// True when `path` exists (file or folder).
bool PathExists(const std::string& path);

// Creates a folder and its parents; throws std::runtime_error on failure.
void MakeDirectories(const std::string& path);

// A data path from a config: absolute paths as they are, relative ones against the swarmsense
// source folder (where models/ and configs/ live).
std::string ResolveDataPath(const std::string& path);

// Formats a double so that reading it back gives the same bits (shortest round-trip form).
std::string ExactDouble(double value);

}  // namespace swarmsense
