#include "src/physics/mujoco_runtime.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

#include "src/core/files.h"
#include "src/core/input_error.h"
#include "src/physics/buffer_sizes.h"

namespace swarmsense {

// MuJoCo's message on one line, at most a few hundred characters.
static std::string CappedError(const std::string& message) {
  std::string text = message;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text.size() > 600 ? text.substr(0, 600) + "..." : text;
}

static void OnMujocoError(const char* message) {
  // MuJoCo cannot go on after an error: say so and stop, never wait for a key
  std::fprintf(stderr, "swarmsense: MuJoCo error: %s\n", message);
  std::fflush(stderr);
  std::exit(3);
}

// While this thread compiles a model, MuJoCo's warnings are about that model: they are kept
// here for the compile to report (never thrown through MuJoCo's frames).
thread_local std::string* g_compile_warnings = nullptr;

// True for a warning of the simulation (mj_warning: contact buffer full, bad qpos, ...), which
// MuJoCo words "<what>. Time = <t>." and counts in mjData; compiling steps the model once, so
// these come during a compile too and are left to SimulationProblem like any other.
static bool IsSimulationWarning(const char* message) {
  return std::strstr(message, " Time = ") != nullptr;
}

static void OnMujocoWarning(const char* message) {
  if (g_compile_warnings && !IsSimulationWarning(message)) {
    *g_compile_warnings += (g_compile_warnings->empty() ? "" : "; ") + std::string(message);
    return;
  }
  // simulation warnings are counted per mjData (d->warning) and handled by SimulationProblem
}

void InstallMujocoHandlers() {
  mju_user_error = OnMujocoError;
  mju_user_warning = OnMujocoWarning;
}

static std::mutex& ParserMutex() {
  static std::mutex mutex;
  return mutex;
}

// mj_loadXML(name, vfs) under the parser lock. A warning while parsing or compiling (a NaN in
// the XML, a value MuJoCo replaced) is an InputError like a failure, naming `source`.
static ModelPtr LoadXmlOrThrow(const char* name, const mjVFS* vfs, const std::string& source) {
  InstallMujocoHandlers();
  char error[1024] = "";
  std::string warnings;
  mjModel* model = nullptr;
  {
    std::lock_guard<std::mutex> lock(ParserMutex());
    g_compile_warnings = &warnings;
    model = mj_loadXML(name, vfs, error, sizeof(error));
    g_compile_warnings = nullptr;
  }
  if (!model) throw InputError(source + ": MuJoCo cannot compile the model: " + CappedError(error));
  // a model with a warning is refused too: MuJoCo went on with values of its own
  ModelPtr owned(model);
  // the compiler catches its own warnings and leaves the last one in the buffer
  if (warnings.empty() && !IsSimulationWarning(error)) warnings = error;
  if (!warnings.empty())
    throw InputError(source + ": MuJoCo warning, model refused: " + CappedError(warnings));
  return owned;
}

ModelPtr CompileMjcf(const std::string& xml, const std::string& name, const std::string& source) {
  // the VFS is about 2 MB: keep it on the heap
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw InputError(source + ": cannot place the model in MuJoCo's VFS");
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  // the parser keeps global state: one compile at a time
  struct VfsDeleter {
    mjVFS* vfs;
    ~VfsDeleter() { mj_deleteVFS(vfs); }
  } deleter{vfs.get()};
  // contact, constraint and stack buffers as large as the scene needs, no larger
  ModelPtr model = LoadXmlOrThrow(name.c_str(), vfs.get(), source);
  FitBuffers(model.get());
  return model;
}

ModelPtr LoadMjcfFile(const std::string& path) {
  // a regular file of bounded size (MuJoCo would read /dev/zero forever, wait on a FIFO)
  if (!PathExists(path)) throw InputError(path + ": MJCF model file not found");
  RequireRegularFile(path, "MJCF model", kMaxModelFileBytes);
  return LoadXmlOrThrow(path.c_str(), nullptr, path);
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
  static const char* kNames[mjNWARNING] = {"near-singular inertia",  "contact buffer full",
                                           "constraint buffer full", "visual geom buffer full",
                                           "bad number in qpos",     "bad number in qvel",
                                           "bad number in qacc",     "bad number in ctrl"};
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
