// Temporary output files that must not outlive an interrupted process (internal to
// renderers/; the video writer's "<path>.part-<pid>").
//
// While a file is registered, SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE first unlink it when
// the signal ends the process (its default action, or the second signal swarmsense's
// InterruptHandlers turns into an immediate exit), then take their previous course; exit()
// unlinks it too. A first signal under InterruptHandlers only records itself (src/core/
// interrupt.h): the writer then throws at its next frame and removes its file as any error does.
// A kill -9 cannot be caught: RemoveStalePartialFiles() (src/core/files.h) removes what such a
// process left.
#pragma once

#include <string>

namespace swarmsense {

// Registers `path` for removal on a fatal signal or exit(); returns its slot (-1 if all 16
// slots are taken: then only the writer's own clean-up applies).
int RegisterPartialFile(const std::string& path);

// Forgets slot `slot` (after the file was renamed into place or removed); -1 is ignored.
void UnregisterPartialFile(int slot);

// Unlinks every registered file (async-signal-safe).
void RemoveRegisteredPartialFiles();

// "<path>.part-<pid>" for this process.
std::string PartialFileName(const std::string& path);

}  // namespace swarmsense
