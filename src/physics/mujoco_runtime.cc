#include "src/physics/mujoco_runtime.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "src/core/files.h"
#include "src/core/input_error.h"

namespace swarmsense {

static void OnMujocoError(const char* message) {
  // MuJoCo cannot go on after an error: say so and stop, never wait for a key
  std::fprintf(stderr, "swarmsense: MuJoCo error: %s\n", message);
  std::fflush(stderr);
  std::exit(3);
}

static void OnMujocoWarning(const char*) {
  // warnings are counted per mjData (d->warning) and handled by SimulationProblem
}

void InstallMujocoHandlers() {
  mju_user_error = OnMujocoError;
  mju_user_warning = OnMujocoWarning;
}

static std::mutex& ParserMutex() {
  static std::mutex mutex;
  return mutex;
}

ModelPtr CompileMjcf(const std::string& xml, const std::string& name, const std::string& source) {
  InstallMujocoHandlers();
  // the VFS is about 2 MB: keep it on the heap
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw InputError(source + ": cannot place the model in MuJoCo's VFS");
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  // the parser keeps global state: one compile at a time
  char error[1024] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard<std::mutex> lock(ParserMutex());
    model = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  }
  mj_deleteVFS(vfs.get());
  if (!model) throw InputError(source + ": MuJoCo cannot compile the model: " + error);
  return ModelPtr(model);
}

ModelPtr LoadMjcfFile(const std::string& path) {
  InstallMujocoHandlers();
  if (!PathExists(path)) throw InputError(path + ": MJCF model file not found");
  char error[1024] = "";
  mjModel* model = nullptr;
  {
    std::lock_guard<std::mutex> lock(ParserMutex());
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  }
  if (!model) throw InputError(path + ": MuJoCo cannot compile the model: " + error);
  return ModelPtr(model);
}

DataPtr MakeData(const mjModel* m) {
  DataPtr d(mj_makeData(m));
  if (!d) {
    std::fprintf(stderr, "swarmsense: out of memory for mjData\n");
    std::abort();
  }
  return d;
}

std::string SimulationProblem(const mjModel* m, const mjData* d) {
  // MuJoCo's own warning counters
  static const char* kNames[mjNWARNING] = {
      "near-singular inertia", "contact buffer full", "constraint buffer full",
      "visual geom buffer full", "bad number in qpos", "bad number in qvel",
      "bad number in qacc", "bad number in ctrl"};
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number > 0) return std::string("MuJoCo warning: ") + kNames[i];
  // and a final look at the state itself
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return "non-finite qpos";
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) return "non-finite qvel";
  return "";
}

bool TouchesGroup(const mjModel* m, const mjData* d, int root_body, int group) {
  for (int i = 0; i < d->ncon; ++i) {
    const int g1 = d->contact[i].geom1, g2 = d->contact[i].geom2;
    const bool mine1 = m->body_rootid[m->geom_bodyid[g1]] == root_body;
    const bool mine2 = m->body_rootid[m->geom_bodyid[g2]] == root_body;
    if ((mine1 && m->geom_group[g2] == group) || (mine2 && m->geom_group[g1] == group)) return true;
  }
  return false;
}

}  // namespace swarmsense
