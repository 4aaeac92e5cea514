// The version and the git revision this binary was built from (generated at build time by
// cmake/git_revision.cmake into the build folder).
#pragma once

namespace swarmsense {

extern const char* const kSwarmsenseVersion;  // the project's version, "0.1.0"
extern const char* const kGitRevision;        // "0123abcd4567", "-dirty" if modified, or "unknown"

}  // namespace swarmsense
