#include "src/physics/buffer_sizes.h"

#include <algorithm>
#include <vector>

namespace swarmsense {

namespace {

constexpr int kNeighbourPairsPerBody = 4;  // 8 neighbours touching at once, each pair counted once
constexpr int kStaticGeomsAtOnce = 2;      // two walls meeting at a corner

// Contact points MuJoCo 2.2.2 makes between two geoms at most (sphere and ellipsoid pairs 1,
// capsule pairs 2, other shapes 4 against a plane or each other).
int PointsPerPair(int type_a, int type_b) {
  auto points = [](int type) {
    if (type == mjGEOM_SPHERE || type == mjGEOM_ELLIPSOID || type == mjGEOM_PLANE) return 1;
    return type == mjGEOM_CAPSULE ? 2 : 4;
  };
  const int a = points(type_a), b = points(type_b);
  if (type_a == mjGEOM_PLANE) return b;
  if (type_b == mjGEOM_PLANE) return a;
  return std::min(a, b) == 1 ? 1 : std::max(a, b);
}

// Constraint rows of one contact between geoms a and b: the higher priority's condim, else the
// larger; pyramidal friction takes 2 (condim - 1) rows.
int RowsPerContact(const mjModel* m, int a, int b) {
  const int pa = m->geom_priority[a], pb = m->geom_priority[b];
  const int condim = pa != pb ? (pa > pb ? m->geom_condim[a] : m->geom_condim[b])
                              : std::max(m->geom_condim[a], m->geom_condim[b]);
  return condim == 1 ? 1 : 2 * (condim - 1);
}

bool Collide(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
         (m->geom_contype[b] & m->geom_conaffinity[a]);
}

bool IsStatic(const mjModel* m, int geom) { return m->body_weldid[m->geom_bodyid[geom]] == 0; }

int RootOf(const mjModel* m, int geom) { return m->body_rootid[m->geom_bodyid[geom]]; }

struct Room {
  int contacts = 0, rows = 0;
  void Add(int points, int rows_each) { contacts += points, rows += points * rows_each; }
};

// The worst single contact partner of geom g among `partners`: (points, rows per point).
std::pair<int, int> WorstPartner(const mjModel* m, int g, const std::vector<int>& partners) {
  std::pair<int, int> worst{0, 0};
  for (int h : partners) {
    if (!Collide(m, g, h)) continue;
    const int points = PointsPerPair(m->geom_type[g], m->geom_type[h]),
              rows = RowsPerContact(m, g, h);
    if (points * rows > worst.first * worst.second) worst = {points, rows};
  }
  return worst;
}

// Room one free body needs: its geoms `own` against planes, walls and other bodies' geoms.
Room BodyRoom(const mjModel* m, const std::vector<int>& own, const std::vector<int>& planes,
              const std::vector<int>& walls, const std::vector<int>& others) {
  Room room;
  for (int g : own) {
    // every plane it collides with, once per contact point
    for (int p : planes)
      if (Collide(m, g, p))
        room.Add(PointsPerPair(m->geom_type[g], mjGEOM_PLANE), RowsPerContact(m, g, p));
    // a corner's walls, then its share of the neighbours' pairs
    const auto wall = WorstPartner(m, g, walls);
    room.Add(kStaticGeomsAtOnce * wall.first, wall.second);
    const auto neighbour = WorstPartner(m, g, others);
    room.Add(kNeighbourPairsPerBody * neighbour.first, neighbour.second);
  }
  return room;
}

// Geoms of free bodies that collide alike (shape, filter, condim, priority): one or two of
// each kind, from different bodies, stand for all as contact partners.
std::vector<int> PartnerKinds(const mjModel* m, const std::vector<std::vector<int>>& own) {
  std::vector<int> kinds;
  auto same = [m](int a, int b) {
    return m->geom_type[a] == m->geom_type[b] && m->geom_contype[a] == m->geom_contype[b] &&
           m->geom_conaffinity[a] == m->geom_conaffinity[b] &&
           m->geom_condim[a] == m->geom_condim[b] && m->geom_priority[a] == m->geom_priority[b];
  };
  for (const std::vector<int>& geoms : own)
    for (int g : geoms) {
      int alike = 0;
      for (int k : kinds) alike += same(g, k) && RootOf(m, k) != RootOf(m, g);
      bool here = false;
      for (int k : kinds) here = here || (same(g, k) && RootOf(m, k) == RootOf(m, g));
      if (alike < 2 && !here) kinds.push_back(g);
    }
  return kinds;
}

}  // namespace

BufferSizes NeededBuffers(const mjModel* m) {
  // collidable geoms: static planes, other static geoms, and each free body's own
  std::vector<int> planes, walls;
  std::vector<std::vector<int>> own(m->nbody);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!m->geom_contype[g] && !m->geom_conaffinity[g]) continue;
    if (IsStatic(m, g))
      (m->geom_type[g] == mjGEOM_PLANE ? planes : walls).push_back(g);
    else
      own[RootOf(m, g)].push_back(g);
  }
  // each free body's room, against the other bodies' kinds of geom
  const std::vector<int> kinds = PartnerKinds(m, own);
  Room total;
  for (int root = 1; root < m->nbody; ++root) {
    if (own[root].empty()) continue;
    std::vector<int> others;
    for (int k : kinds)
      if (RootOf(m, k) != root) others.push_back(k);
    const Room room = BodyRoom(m, own[root], planes, walls, others);
    total.contacts += room.contacts, total.rows += room.rows;
  }
  // rows of limited joints, dof friction and equalities, a margin, then the solver's scratch
  int other_rows = 6 * m->neq + m->ntendon;
  for (int j = 0; j < m->njnt; ++j) other_rows += m->jnt_limited[j];
  for (int v = 0; v < m->nv; ++v) other_rows += m->dof_frictionloss[v] > 0;
  BufferSizes sizes;
  sizes.contacts = total.contacts + 20;
  sizes.rows = total.rows + other_rows + 20;
  const long nv = m->nv, rows = sizes.rows;
  long stack = 10 * nv * nv + 200 * rows + 100 * nv + 10000;
  if (m->opt.solver == mjSOL_PGS) stack += 5 * nv * rows;
  sizes.stack = static_cast<int>(std::min<long>(stack, 1L << 30));
  return sizes;
}

void FitBuffers(mjModel* m) {
  const BufferSizes sizes = NeededBuffers(m);
  m->nconmax = sizes.contacts;
  m->njmax = sizes.rows;
  m->nstack = sizes.stack;
}

}  // namespace swarmsense
