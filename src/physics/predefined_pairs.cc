#include "src/physics/predefined_pairs.h"

#include "src/core/files.h"

namespace swarmsense {

namespace {

bool Collides(const mjModel* m, int g) { return m->geom_contype[g] || m->geom_conaffinity[g]; }

// The attributes of a pair's contact: those of `g`, the geom of higher priority (friction as
// MuJoCo widens a geom's 3 coefficients to a contact's 5: slide twice, spin, roll twice).
std::string ContactAttributes(const mjModel* m, int g) {
  const mjtNum* f = m->geom_friction + 3 * g;
  std::string text = " condim=\"" + std::to_string(m->geom_condim[g]) + "\" friction=\"" +
                     ExactDouble(f[0]) + " " + ExactDouble(f[0]) + " " + ExactDouble(f[1]) + " " +
                     ExactDouble(f[2]) + " " + ExactDouble(f[2]) + "\" solref=\"";
  for (int i = 0; i < mjNREF; ++i)
    text += (i ? " " : "") + ExactDouble(m->geom_solref[mjNREF * g + i]);
  text += "\" solimp=\"";
  for (int i = 0; i < mjNIMP; ++i)
    text += (i ? " " : "") + ExactDouble(m->geom_solimp[mjNIMP * g + i]);
  return text + "\"";
}

}  // namespace

std::string PredefinedPairsXml(const mjModel* m) {
  if (m->npair || m->nexclude || mjENABLED(mjENBL_OVERRIDE) || m->opt.collision != mjCOL_ALL)
    return "";
  // the one moving body whose geoms can collide
  int body = -1;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || !Collides(m, g)) continue;
    if (body >= 0 && b != body) return "";
    body = b;
  }
  if (body < 0 || m->body_weldid[body] == 0) return "";
  // world geoms against the body's, in geom order, where their bits let them touch
  std::string pairs;
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    if (m->geom_bodyid[g1] != 0) continue;
    for (int g2 = 0; g2 < m->ngeom; ++g2) {
      if (m->geom_bodyid[g2] != body) continue;
      if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
          !(m->geom_contype[g2] & m->geom_conaffinity[g1]))
        continue;
      if (m->geom_priority[g1] == m->geom_priority[g2] || m->geom_margin[g1] ||
          m->geom_margin[g2] || m->geom_gap[g1] || m->geom_gap[g2])
        return "";
      const char* name1 = mj_id2name(m, mjOBJ_GEOM, g1);
      const char* name2 = mj_id2name(m, mjOBJ_GEOM, g2);
      if (!name1 || !name2) return "";
      const int higher = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
      pairs += "<pair geom1=\"" + std::string(name1) + "\" geom2=\"" + name2 + "\"" +
               ContactAttributes(m, higher) + "/>";
    }
  }
  return pairs.empty() ? "" : "<contact>" + pairs + "</contact>";
}

std::string WithPredefinedPairs(const std::string& xml, const std::string& pairs) {
  std::string out = xml;
  const size_t option = out.find("<option ");
  const size_t end = out.rfind("</mujoco>");
  if (option == std::string::npos || end == std::string::npos || pairs.empty()) return xml;
  out.insert(end, pairs);
  out.insert(option + 8, "collision=\"predefined\" ");
  return out;
}

}  // namespace swarmsense
