// Small file helpers: whole-file reads, atomic writes, and checks of paths the user gives.
#pragma once

#include <cstddef>
#include <string>

namespace swarmsense {

// Largest YAML file (config, campaign, style): 16 MiB; ParseYaml refuses longer text.
inline constexpr size_t kMaxYamlFileBytes = size_t{16} << 20;
// Largest MJCF model file: 64 MiB.
inline constexpr size_t kMaxModelFileBytes = size_t{64} << 20;
// Largest file ReadFileOrThrow reads unless told otherwise (genomes, checkpoints, tables; a
// checkpoint of 10,000 genomes of 119 genes holds about 24 MB): 256 MiB.
inline constexpr size_t kMaxInputFileBytes = size_t{256} << 20;

// Reads a whole regular file of at most `max_bytes`; throws InputError naming `what` and the
// path if it is missing, unreadable, larger, or not a regular file (a folder, FIFO or device:
// checked before reading, so nothing blocks or reads forever).
std::string ReadFileOrThrow(const std::string& path, const std::string& what,
                            size_t max_bytes = kMaxInputFileBytes);

// The checks of ReadFileOrThrow without reading, for files another library opens (MJCF
// through mj_loadXML); throws the same InputError.
void RequireRegularFile(const std::string& path, const std::string& what, size_t max_bytes);

// Throws InputError unless `path` is a folder or can be created as one: not empty, no file and
// no dangling symbolic link on the way, the nearest existing folder writable. `flag` names the
// argument in messages (e.g. "--out").
void RequireFolderPath(const std::string& path, const std::string& flag);

// Throws InputError unless a file can be written at `path`: not empty, not a folder, its folder
// exists and is writable. `flag` names the argument in messages (e.g. "-o").
void RequireOutputFilePath(const std::string& path, const std::string& flag);

// Writes `content` to `path` atomically: a temporary file beside it, flushed and fsync'ed,
// then renamed over `path`. A reader never sees a half-written file; on error (a full disk:
// at write, fsync or close) the temporary is removed, the old file stays and
// std::runtime_error is thrown with the system's reason.
void WriteFileAtomically(const std::string& path, const std::string& content);

// Removes "<path>.part-<pid>" files beside `path` whose process no longer runs (what a render or
// recording killed by kill -9 left).
void RemoveStalePartialFiles(const std::string& path);

// True when `path` exists (file or folder).
bool PathExists(const std::string& path);

// True when folders `a` and `b` are the same one (spelt alike, or through a link).
bool SameFolder(const std::string& a, const std::string& b);

// Creates a folder and its parents; throws std::runtime_error on failure.
void MakeDirectories(const std::string& path);

// A data path from a config: absolute paths as they are, relative ones against the swarmsense
// source folder (where models/ and configs/ live).
std::string ResolveDataPath(const std::string& path);

// Formats a double so that reading it back gives the same bits (shortest round-trip form).
std::string ExactDouble(double value);

}  // namespace swarmsense
