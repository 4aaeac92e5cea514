#include "renderers/flat_cylinder.h"

#include <GL/gl.h>

#include <cmath>

#include "renderers/offscreen_context.h"

namespace swarmsense {

namespace {

// MuJoCo 2.2.2's built-in lists: sphere, its two halves, closed cylinder, open cylinder, haze,
// box, cone
constexpr int kBuiltinLists = 8;
constexpr int kCylinderList = 3;

// The legacy GL calls a display list is recorded with.
struct ListCalls {
  decltype(&glNewList) new_list = reinterpret_cast<decltype(&glNewList)>(GlFunction("glNewList"));
  decltype(&glEndList) end_list = reinterpret_cast<decltype(&glEndList)>(GlFunction("glEndList"));
  decltype(&glBegin) begin = reinterpret_cast<decltype(&glBegin)>(GlFunction("glBegin"));
  decltype(&glEnd) end = reinterpret_cast<decltype(&glEnd)>(GlFunction("glEnd"));
  decltype(&glNormal3fv) normal =
      reinterpret_cast<decltype(&glNormal3fv)>(GlFunction("glNormal3fv"));
  decltype(&glVertex3fv) vertex =
      reinterpret_cast<decltype(&glVertex3fv)>(GlFunction("glVertex3fv"));
};

// MuJoCo's render_context.c expressions: slice j's azimuth, a disk's ring radius, a band's height.
float Azimuth(int j, int slices) {
  return static_cast<float>((2.0f * mjPI * j) / static_cast<float>(slices));
}
float RingRadius(int i, int rings) { return i / static_cast<float>(rings); }
float BandHeight(int i, int bands) { return 2 * i / static_cast<float>(bands) - 1; }

struct Vertex {
  float v[3], n[3];
};

// A point of a disk at z = sign, and of the side (normal radial).
Vertex DiskPoint(float azimuth, float radius, int sign) {
  return {{std::cos(azimuth) * radius, std::sin(azimuth) * radius, static_cast<float>(sign)},
          {0, 0, static_cast<float>(sign)}};
}
Vertex SidePoint(float azimuth, float height) {
  const float x = std::cos(azimuth), y = std::sin(azimuth), length = std::sqrt(x * x + y * y);
  return {{x, y, height}, {x / length, y / length, 0}};
}

void Emit(const ListCalls& gl, const Vertex& p) {
  gl.normal(p.n);
  gl.vertex(p.v);
}

// A disk at z = sign (+1 top, -1 bottom) of `rings` rings: MuJoCo's outer ring of quads (in its
// vertex order, so that they split into the same triangles), inside it one fan, both wound
// outward as MuJoCo winds them.
void Disk(const ListCalls& gl, int sign, int slices, int rings) {
  const float inner = rings >= 2 ? RingRadius(rings - 1, rings) : 1.0f;
  const Vertex centre = {{0, 0, static_cast<float>(sign)}, {0, 0, static_cast<float>(sign)}};
  gl.begin(GL_TRIANGLES);
  for (int j = 0; j < slices; ++j) {
    const Vertex a = DiskPoint(Azimuth(j, slices), inner, sign);
    const Vertex b = DiskPoint(Azimuth(j + 1, slices), inner, sign);
    if (sign > 0) {
      Emit(gl, a), Emit(gl, b), Emit(gl, centre);
    } else {
      Emit(gl, centre), Emit(gl, b), Emit(gl, a);
    }
  }
  gl.end();
  if (rings < 2) return;
  gl.begin(GL_QUADS);
  for (int j = 0; j < slices; ++j) {
    const float a1 = Azimuth(j, slices), a2 = Azimuth(j + 1, slices);
    const Vertex q[4] = {DiskPoint(a1, 1.0f, sign), DiskPoint(a2, 1.0f, sign),
                         DiskPoint(a2, inner, sign), DiskPoint(a1, inner, sign)};
    for (int k = 0; k < 4; ++k) Emit(gl, q[sign > 0 ? k : 3 - k]);
  }
  gl.end();
}

// The side from z = -1 to +1: MuJoCo's top band of `bands`, and one band below it.
void Side(const ListCalls& gl, int slices, int bands) {
  const float top = BandHeight(bands, bands), below = BandHeight(bands - 1, bands);
  const float edges[3] = {BandHeight(0, bands), below, top};
  gl.begin(GL_QUADS);
  for (int band = bands >= 2 ? 0 : 1; band < 2; ++band) {
    const float h1 = edges[band], h2 = edges[band + 1];
    for (int j = 0; j < slices; ++j) {
      const float a1 = Azimuth(j, slices), a2 = Azimuth(j + 1, slices);
      Emit(gl, SidePoint(a1, h1)), Emit(gl, SidePoint(a2, h1));
      Emit(gl, SidePoint(a2, h2)), Emit(gl, SidePoint(a1, h2));
    }
  }
  gl.end();
}

}  // namespace

bool FlattenCylinderList(const mjModel* m, const mjrContext& context) {
  if (context.rangeBuiltin != kBuiltinLists || context.baseBuiltin == 0) return false;
  const ListCalls gl;
  // bottom disk, side, top disk: MuJoCo's order, so that equal depths resolve alike
  const int slices = m->vis.quality.numslices, stacks = m->vis.quality.numstacks;
  gl.new_list(context.baseBuiltin + kCylinderList, GL_COMPILE);
  Disk(gl, -1, slices, stacks / 2);
  Side(gl, slices, stacks);
  Disk(gl, +1, slices, stacks / 2);
  gl.end_list();
  return true;
}

}  // namespace swarmsense
