#include "renderers/sector_meshes.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "src/core/input_error.h"

namespace swarmsense {

namespace {

constexpr int kSectorGroup = 5;           // geom group the renderer never shows
constexpr double kMaxSegmentDegrees = 3;  // arc resolution: under 0.3 px error at 700 px radius

std::string MeshName(int degrees) { return "swarmsense_sector_" + std::to_string(degrees); }
std::string ReferenceName(int degrees) {
  return "swarmsense_sector_ref_" + std::to_string(degrees);
}

void Append(std::string* text, double a, double b, double c) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%.9g %.9g %.9g ", a, b, c);
  *text += buffer;
}

void AppendFace(std::string* text, int a, int b, int c) {
  *text += std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " ";
}

// The slab of one opening: vertices, normals and outward-wound faces.
//   vertex 0 apex top, 1 apex bottom, 2 + 2i arc point i top, 3 + 2i arc point i bottom
void SectorSlab(int degrees, tinyxml2::XMLElement* mesh) {
  const int segments = static_cast<int>(std::ceil(degrees / kMaxSegmentDegrees));
  const double h = 0.5 * kSectorThickness;
  std::string vertex, normal, face;
  // apex and arc points, top then bottom, normals straight up and down
  Append(&vertex, 0, 0, h), Append(&normal, 0, 0, 1);
  Append(&vertex, 0, 0, -h), Append(&normal, 0, 0, -1);
  for (int i = 0; i <= segments; ++i) {
    const double a = (-0.5 * degrees + degrees * static_cast<double>(i) / segments) * M_PI / 180;
    Append(&vertex, std::cos(a), std::sin(a), h), Append(&normal, 0, 0, 1);
    Append(&vertex, std::cos(a), std::sin(a), -h), Append(&normal, 0, 0, -1);
  }
  // top and bottom fans, and the arc's side
  for (int i = 0; i < segments; ++i) {
    const int t0 = 2 + 2 * i, b0 = 3 + 2 * i, t1 = 4 + 2 * i, b1 = 5 + 2 * i;
    AppendFace(&face, 0, t0, t1);
    AppendFace(&face, 1, b1, b0);
    AppendFace(&face, b0, b1, t1);
    AppendFace(&face, b0, t1, t0);
  }
  // the two straight sides
  const int tn = 2 + 2 * segments, bn = 3 + 2 * segments;
  AppendFace(&face, 1, 2, 0);
  AppendFace(&face, 1, 3, 2);
  AppendFace(&face, 1, 0, tn);
  AppendFace(&face, 1, tn, bn);
  mesh->SetAttribute("vertex", vertex.c_str());
  mesh->SetAttribute("normal", normal.c_str());
  mesh->SetAttribute("face", face.c_str());
}

// The first child `name` of `parent`, created when absent.
tinyxml2::XMLElement* Section(tinyxml2::XMLElement* parent, const char* name) {
  tinyxml2::XMLElement* section = parent->FirstChildElement(name);
  return section ? section : parent->InsertNewChildElement(name);
}

}  // namespace

std::string WithSectorMeshes(const std::string& scene_xml) {
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* root = nullptr;
  if (doc.Parse(scene_xml.c_str(), scene_xml.size()) != tinyxml2::XML_SUCCESS ||
      !(root = doc.FirstChildElement("mujoco")))
    throw InputError("display scene is not an MJCF document: " + std::string(doc.ErrorStr()));
  tinyxml2::XMLElement* asset = Section(root, "asset");
  tinyxml2::XMLElement* world = Section(root, "worldbody");
  for (int degrees = 1; degrees <= kSectorMaxDegrees; ++degrees) {
    // the mesh, and its hidden reference geom at the origin
    tinyxml2::XMLElement* mesh = asset->InsertNewChildElement("mesh");
    mesh->SetAttribute("name", MeshName(degrees).c_str());
    SectorSlab(degrees, mesh);
    tinyxml2::XMLElement* geom = world->InsertNewChildElement("geom");
    geom->SetAttribute("name", ReferenceName(degrees).c_str());
    geom->SetAttribute("type", "mesh");
    geom->SetAttribute("mesh", MeshName(degrees).c_str());
    geom->SetAttribute("group", kSectorGroup);
    geom->SetAttribute("rgba", "0 0 0 0");
    geom->SetAttribute("contype", 0);
    geom->SetAttribute("conaffinity", 0);
  }
  tinyxml2::XMLPrinter printer(nullptr, true);
  doc.Print(&printer);
  return printer.CStr();
}

SectorMeshes::SectorMeshes(const mjModel* m) {
  for (int degrees = 1; degrees <= kSectorMaxDegrees; ++degrees) {
    const int geom = mj_name2id(m, mjOBJ_GEOM, ReferenceName(degrees).c_str());
    if (geom < 0 || m->geom_type[geom] != mjGEOM_MESH)
      throw std::runtime_error("display model lacks sector mesh " + MeshName(degrees));
    // the reference geom sits in the world body: its pos/quat are the mesh frame's
    Mesh mesh;
    mesh.id = m->geom_dataid[geom];
    for (int i = 0; i < 3; ++i) mesh.pos[i] = m->geom_pos[3 * geom + i];
    mju_quat2Mat(mesh.mat.data(), m->geom_quat + 4 * geom);
    meshes_.push_back(mesh);
  }
}

int SectorMeshes::Add(const SceneView::Sector& sector, double z, double thickness,
                      const float rgba[4], mjvScene* scene) const {
  const double degrees = sector.opening * 180 / M_PI;
  if (!(sector.range > 0) || !(degrees >= 0.5)) return 0;
  // mjr_render draws every transparent geom twice (front to back, then back to front): each
  // pass gets the alpha that makes both together `rgba[3]`
  float layer[4] = {rgba[0], rgba[1], rgba[2], rgba[3]};
  if (rgba[3] < 1) layer[3] = static_cast<float>(1 - std::sqrt(1 - rgba[3]));
  // up to 180 deg in one mesh, wider in two halves side by side
  if (degrees <= kSectorMaxDegrees + 0.5)
    return AddPart(sector, static_cast<int>(std::lround(degrees)), sector.direction, z, thickness,
                   layer, scene);
  const double half = std::min(0.5 * sector.opening, M_PI);
  const int half_degrees = static_cast<int>(std::lround(half * 180 / M_PI));
  int added = 0;
  for (double side : {-0.5, 0.5})
    added +=
        AddPart(sector, half_degrees, sector.direction + side * half, z, thickness, layer, scene);
  return added;
}

bool SectorMeshes::AddPart(const SceneView::Sector& sector, int degrees, double direction, double z,
                           double thickness, const float rgba[4], mjvScene* scene) const {
  if (scene->ngeom >= scene->maxgeom) return false;
  const Mesh& mesh = meshes_[std::clamp(degrees, 1, kSectorMaxDegrees) - 1];
  // world <- sector frame: turn by the axis, scale the radius to the range and the slab
  const double c = std::cos(direction), s = std::sin(direction), r = sector.range;
  const double t = thickness / kSectorThickness;
  const mjtNum turn_scale[9] = {c * r, -s * r, 0, s * r, c * r, 0, 0, 0, t};
  mjtNum mat[9], offset[3];
  mju_mulMatMat(mat, turn_scale, mesh.mat.data(), 3, 3, 3);
  mju_mulMatVec(offset, turn_scale, mesh.pos.data(), 3, 3);
  const mjtNum pos[3] = {sector.origin.x() + offset[0], sector.origin.y() + offset[1],
                         z + offset[2]};
  // a decor mesh geom
  mjvGeom* geom = scene->geoms + scene->ngeom++;
  const mjtNum size[3] = {r, r, thickness};
  mjv_initGeom(geom, mjGEOM_MESH, size, pos, mat, rgba);
  geom->dataid = 2 * mesh.id;  // 2.2.2's mjvGeom: 2 * mesh id (+ 1 for its convex hull)
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->transparent = rgba[3] < 1;
  return true;
}

}  // namespace swarmsense
