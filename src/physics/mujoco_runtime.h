// MuJoCo set-up shared by every scenario: error handlers, loading MJCF text through the VFS,
// owning pointers, and checks that a simulation is still sound.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace swarmsense {

// Installs swarmsense's MuJoCo handlers (idempotent). Errors print and exit with code 3
// (never "Press Enter"); warnings are counted in mjData and never write MUJOCO_LOG.TXT.
void InstallMujocoHandlers();

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text through MuJoCo's VFS (as file `name`); thread-safe (serialised).
// Throws InputError "<source>: MuJoCo cannot compile the model: <message>" on failure. Its
// contact, constraint and stack buffers are fitted to the scene (FitBuffers).
ModelPtr CompileMjcf(const std::string& xml, const std::string& name, const std::string& source);

// Loads an MJCF file from disk; throws InputError naming the path when missing or invalid.
ModelPtr LoadMjcfFile(const std::string& path);

// New mjData for `m`, reset to qpos0.
DataPtr MakeData(const mjModel* m);

// Empty when the simulation is sound; else what went wrong (MuJoCo warning, non-finite state).
std::string SimulationProblem(const mjModel* m, const mjData* d);

// True when a geom of the subtree rooted at top-level body `root_body` touches a geom in
// geom group `group` in the current contact list.
bool TouchesGroup(const mjModel* m, const mjData* d, int root_body, int group);

}  // namespace swarmsense
