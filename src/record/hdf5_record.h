// Writing a TrialRecording as one HDF5 file (docs/recording.md: layout, units, timing).
//
// Why HDF5: one file holds arrays of different shapes (steps x robots, steps x robots x
// inputs, tables of messages), with units and names as attributes, compressed, and numpy reads
// any of them in one line (`h5py.File(f)["robots/x"][:]`); Debian packages the C library
// (libhdf5-dev) and the Python reader (python3-h5py).
#pragma once

#include <string>

#include "src/record/trial_recording.h"

namespace swarmsense {

// Writes `recording` to `path`: built in memory, then written atomically (WriteFileAtomically,
// src/core/files.h), so a full disk gives the system's reason ("No space left on device") and
// leaves nothing; "<path>.part-<pid>" files of recordings killed earlier are removed. Throws
// std::runtime_error naming the path when HDF5 cannot build it or the file cannot be written.
void WriteHdf5Record(const TrialRecording& recording, const std::string& path);

}  // namespace swarmsense
