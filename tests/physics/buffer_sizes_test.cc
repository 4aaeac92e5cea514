// Contact, constraint and stack buffers fitted to a scene (src/physics/buffer_sizes.h): the
// bound against hand counts, and against MuJoCo's own use when every body of a scene is jammed
// against its neighbours.
#include "src/physics/buffer_sizes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "scenarios/registry.h"
#include "src/physics/mujoco_runtime.h"
#include "src/run/experiment_config.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::SourcePath;

// A floor, one wall box and `bodies` free bodies of `body_xml` (geoms of one robot) in a row.
std::string RowScene(int bodies, const std::string& body_xml) {
  std::string xml =
      "<mujoco><worldbody>"
      "<geom type=\"plane\" size=\"5 5 0.1\" contype=\"1\" conaffinity=\"1\" condim=\"3\"/>"
      "<geom type=\"box\" pos=\"3 0 0.1\" size=\"0.1 3 0.1\" contype=\"2\" conaffinity=\"2\" "
      "condim=\"1\"/>";
  for (int i = 0; i < bodies; ++i)
    xml +=
        "<body pos=\"" + std::to_string(0.3 * i) + " 0 0.05\"><freejoint/>" + body_xml + "</body>";
  return xml + "</worldbody></mujoco>";
}

// Experiment B's kinematic chassis: one frictionless sphere that touches no floor.
const char* kChassis =
    "<geom type=\"sphere\" size=\"0.05\" contype=\"2\" conaffinity=\"2\" condim=\"1\" "
    "priority=\"1\"/>";
// Its wheeled twin's ground geoms: two wheels with friction and two frictionless casters.
const char* kWheelsAndCasters =
    "<geom type=\"sphere\" size=\"0.02\" pos=\"0 0.05 -0.03\" contype=\"1\" conaffinity=\"1\" "
    "condim=\"3\"/>"
    "<geom type=\"sphere\" size=\"0.02\" pos=\"0 -0.05 -0.03\" contype=\"1\" conaffinity=\"1\" "
    "condim=\"3\"/>"
    "<geom type=\"sphere\" size=\"0.01\" pos=\"0.035 0 -0.04\" contype=\"1\" conaffinity=\"1\" "
    "condim=\"1\" priority=\"1\"/>"
    "<geom type=\"sphere\" size=\"0.01\" pos=\"-0.035 0 -0.04\" contype=\"1\" conaffinity=\"1\" "
    "condim=\"1\" priority=\"1\"/>";

TEST(BufferSizes, KinematicSpheresNeedOneRowPerContactWithTwoWallsAndEightNeighbours) {
  // per body: 2 wall contacts + 4 neighbour pairs, one point and one row each = 6; three bodies
  // 18, plus 20 spare contacts and rows
  ModelPtr m = CompileMjcf(RowScene(3, kChassis), "row.xml", "test");
  const BufferSizes sizes = NeededBuffers(m.get());
  EXPECT_EQ(sizes.contacts, 38);
  EXPECT_EQ(sizes.rows, 38);
  // stack: 10 nv^2 + 200 rows + 100 nv + 10000 with nv = 18: 3240 + 7600 + 1800 + 10000
  EXPECT_EQ(sizes.stack, 22640);
}

TEST(BufferSizes, WheeledRobotsCountFrictionRowsOfWheelsAndCastersOnTheFloor) {
  // chassis: 2 walls + 4 neighbours = 6 contacts, 6 rows; each wheel: the floor (condim 3: 4
  // rows) + 4 neighbour wheels (4 rows each) = 5 contacts, 20 rows; each caster (priority 1,
  // condim 1): floor + 4 neighbours = 5 contacts, 5 rows. A robot: 26 contacts, 56 rows.
  ModelPtr m =
      CompileMjcf(RowScene(2, std::string(kChassis) + kWheelsAndCasters), "row.xml", "test");
  const BufferSizes sizes = NeededBuffers(m.get());
  EXPECT_EQ(sizes.contacts, 2 * 26 + 20);
  EXPECT_EQ(sizes.rows, 2 * 56 + 20);
}

TEST(BufferSizes, CompiledScenesCarryTheFittedSizes) {
  ModelPtr m = CompileMjcf(RowScene(3, kChassis), "row.xml", "test");
  EXPECT_EQ(m->nconmax, 38);
  EXPECT_EQ(m->njmax, 38);
  EXPECT_EQ(m->nstack, 22640);
}

// A scene of a config's condition, jammed: every free body's centre on a hexagonal lattice at
// 0.9 body diameters (each overlaps up to 6 neighbours), then 30 MuJoCo steps. MuJoCo's own
// counts of what it used must fit, with the stack at most half used.
struct Jam {
  std::string config;
  std::string fidelity;
  int condition;
  double diameter;  // m, the bodies' diameter (the drones' across their width)
  std::string name;
};

void PrintTo(const Jam& jam, std::ostream* os) { *os << jam.name; }

class JammedScene : public ::testing::TestWithParam<Jam> {};

TEST_P(JammedScene, FitsInItsBuffersWithHalfTheStackSpare) {
  Experiment e = LoadExperiment(SourcePath("configs/" + GetParam().config),
                                {{"fidelity", GetParam().fidelity}}, ScenarioNames(), MakeScenario);
  ModelPtr m = CompileMjcf(e.scenario->SceneXml(GetParam().condition), "jam.xml", "test");
  DataPtr d = MakeData(m.get());
  const double spacing = 0.9 * GetParam().diameter;
  int placed = 0;
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_parentid[b] != 0 || m->body_jntnum[b] == 0) continue;
    // lattice row and column; free joints hold absolute positions, slide joints offsets
    const int side = 12, row = placed / side, column = placed % side;
    const double x = spacing * (column + 0.5 * (row % 2)), y = spacing * row * std::sqrt(3.0) / 2;
    const int q = m->jnt_qposadr[m->body_jntadr[b]];
    const bool free = m->jnt_type[m->body_jntadr[b]] == mjJNT_FREE;
    d->qpos[q] = x - (free ? 0 : m->body_pos[3 * b]);
    d->qpos[q + 1] = y - (free ? 0 : m->body_pos[3 * b + 1]);
    ++placed;
  }
  ASSERT_GT(placed, 1);
  for (int i = 0; i < 30; ++i) mj_step(m.get(), d.get());
  EXPECT_EQ(SimulationProblem(m.get(), d.get()), "");
  EXPECT_GE(d->maxuse_con, placed - 1) << "the bodies should touch";
  EXPECT_LE(d->maxuse_con, m->nconmax);
  EXPECT_LE(d->maxuse_efc, m->njmax);
  EXPECT_LE(2 * d->maxuse_stack, m->nstack) << "stack used " << d->maxuse_stack;
  RecordProperty("maxuse", std::to_string(d->maxuse_con) + " contacts, " +
                               std::to_string(d->maxuse_efc) + " rows, " +
                               std::to_string(d->maxuse_stack) + " stack");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, JammedScene,
    ::testing::Values(Jam{"predator_prey/scaled.yaml", "kinematic", 0, 0.1, "B_scaled_kinematic"},
                      Jam{"predator_prey/collective.yaml", "kinematic", 8, 0.1,
                          "B_20robots_kinematic"},
                      Jam{"predator_prey/collective.yaml", "wheeled", 8, 0.1, "B_20robots_wheeled"},
                      Jam{"predator_prey/collective.yaml", "aquatic", 8, 0.1, "B_20robots_aquatic"},
                      Jam{"nest_foraging/collective.yaml", "kinematic", 0, 1.0, "C_kinematic"},
                      Jam{"nest_foraging/collective.yaml", "wheeled", 0, 1.0, "C_wheeled"},
                      Jam{"intruder/collective.yaml", "kinematic", 0, 0.4, "intruder_kinematic"},
                      Jam{"intruder/collective.yaml", "aquatic", 0, 0.4, "intruder_aquatic"}),
    [](const ::testing::TestParamInfo<Jam>& info) { return info.param.name; });

}  // namespace
}  // namespace swarmsense
