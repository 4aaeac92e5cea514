// Flat circular-sector meshes for drawing sensor fields of view into a MuJoCo scene.
//
// MuJoCo 2.2.2 has no triangle primitive, so a field of view is drawn as a mesh geom: the
// display model gets one mesh per whole opening of 1..180 deg, each a 2 mm thick slab of
// radius 1 m with its apex at the origin and its axis along +x (convex, with its own faces
// and up/down normals). A sector of range r, opening a and axis phi is that mesh scaled by
// (r, r, thickness / 2 mm) and turned by phi through the mjvGeom's mat (mjr honours a scaling
// mat); openings over 180 deg are two halves. The compiler re-centres and re-orients every mesh
// (2.2.2 has no mesh_pos), so each mesh has a hidden reference geom at the world origin (group 5,
// alpha 0) whose compiled pos/quat say where the mesh's own frame sits.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "src/eval/scene_view.h"

namespace swarmsense {

inline constexpr int kSectorMaxDegrees = 180;      // largest mesh; wider sectors are two halves
inline constexpr double kSectorThickness = 0.002;  // m, the meshes' slab thickness

// `scene_xml` with the sector meshes and their reference geoms added (throws InputError when
// it is not an MJCF document).
std::string WithSectorMeshes(const std::string& scene_xml);

// The meshes of a model compiled from WithSectorMeshes().
class SectorMeshes {
 public:
  SectorMeshes() = default;
  // Looks up every mesh and its reference geom; throws std::runtime_error if one is missing.
  explicit SectorMeshes(const mjModel* m);

  // Appends the geoms of `sector`, a slab `thickness` m thick centred at height `z` (m), to
  // `scene` with colour `rgba`; returns the number of geoms added (0 when the sector is empty
  // or the scene is full).
  int Add(const SceneView::Sector& sector, double z, double thickness, const float rgba[4],
          mjvScene* scene) const;

 private:
  struct Mesh {
    int id = -1;                  // mesh id
    std::array<double, 3> pos{};  // m, the mesh frame in the sector frame
    std::array<double, 9> mat{};  // row-major rotation of the mesh frame
  };
  // One mesh (opening in whole degrees, 1..180) with its axis at `direction`.
  bool AddPart(const SceneView::Sector& sector, int degrees, double direction, double z,
               double thickness, const float rgba[4], mjvScene* scene) const;
  std::vector<Mesh> meshes_;  // index: degrees - 1
};

}  // namespace swarmsense
