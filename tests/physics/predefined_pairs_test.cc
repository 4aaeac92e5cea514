#include "src/physics/predefined_pairs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "src/physics/mujoco_runtime.h"

namespace swarmsense {
namespace {

// A floor (touches nothing of the robot's), two walls 0.5 m either side of the origin and a
// 5 cm planar sphere robot of priority 1, as experiment A's kinematic scene has them; `more`
// goes into the worldbody.
std::string Scene(const std::string& more = "") {
  return "<mujoco><option timestep=\"0.1\" integrator=\"Euler\" gravity=\"0 0 0\"/><worldbody>"
         "<geom name=\"floor\" type=\"plane\" size=\"1 1 0.1\" contype=\"1\" conaffinity=\"1\"/>"
         "<geom name=\"east\" type=\"box\" pos=\"0.525 0 0.05\" size=\"0.025 1 0.05\" "
         "contype=\"2\" conaffinity=\"2\" condim=\"1\"/>"
         "<geom name=\"west\" type=\"box\" pos=\"-0.525 0 0.05\" size=\"0.025 1 0.05\" "
         "contype=\"2\" conaffinity=\"2\" condim=\"1\"/>"
         "<body name=\"robot\" pos=\"0 0 0.05\"><joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
         "<joint name=\"y\" type=\"slide\" axis=\"0 1 0\"/><joint name=\"yaw\" type=\"hinge\" "
         "axis=\"0 0 1\"/>"
         "<geom name=\"chassis\" type=\"sphere\" size=\"0.05\" mass=\"0.15\" contype=\"2\" "
         "conaffinity=\"2\" condim=\"1\" priority=\"1\"/>"
         "<geom name=\"nose\" type=\"box\" size=\"0.01 0.01 0.01\" pos=\"0.03 0 0\" contype=\"0\" "
         "conaffinity=\"0\" mass=\"0\"/>"
         "</body>" +
         more + "</worldbody></mujoco>";
}

TEST(PredefinedPairs, TheWallsAgainstTheRobotOnlyWithTheRobotsParameters) {
  ModelPtr m = CompileMjcf(Scene(), "pairs.xml", "test");
  const std::string pairs = PredefinedPairsXml(m.get());
  // the floor cannot touch the chassis (contype 1 vs 2) and the nose touches nothing; the
  // parameters are the chassis's (priority 1), here MuJoCo's defaults
  EXPECT_EQ(
      pairs,
      "<contact><pair geom1=\"east\" geom2=\"chassis\" condim=\"1\" friction=\"1 1 0.005 1e-04 "
      "1e-04\" "
      "solref=\"0.02 1\" solimp=\"0.9 0.95 0.001 0.5 2\"/><pair geom1=\"west\" geom2=\"chassis\" "
      "condim=\"1\" friction=\"1 1 0.005 1e-04 1e-04\" solref=\"0.02 1\" solimp=\"0.9 0.95 0.001 "
      "0.5 2\"/></contact>");
}

TEST(PredefinedPairs, NoneWithASecondMovingBodyOrEqualPriorities) {
  const std::string second =
      "<body pos=\"0.2 0 0.05\"><joint type=\"slide\" axis=\"1 0 0\"/>"
      "<geom type=\"sphere\" size=\"0.05\" contype=\"2\" conaffinity=\"2\"/></body>";
  EXPECT_EQ(PredefinedPairsXml(CompileMjcf(Scene(second), "two.xml", "test").get()), "");
  std::string equal = Scene();
  equal.replace(equal.find(" priority=\"1\""), std::strlen(" priority=\"1\""), "");
  EXPECT_EQ(PredefinedPairsXml(CompileMjcf(equal, "equal.xml", "test").get()), "");
}

TEST(PredefinedPairs, TheSameStepsBitForBitIntoBothWalls) {
  // the robot driven into the east wall, then the west one, 60 steps each way at 0.3 m/s
  const std::string xml = Scene();
  ModelPtr dynamic = CompileMjcf(xml, "dynamic.xml", "test");
  ModelPtr predefined =
      CompileMjcf(WithPredefinedPairs(xml, PredefinedPairsXml(dynamic.get())), "pairs.xml", "test");
  ASSERT_EQ(predefined->opt.collision, mjCOL_PAIR);
  ASSERT_EQ(predefined->npair, 2);
  DataPtr a = MakeData(dynamic.get()), b = MakeData(predefined.get());
  int touching = 0;
  for (int s = 0; s < 120; ++s) {
    for (mjData* d : {a.get(), b.get()}) {
      d->qvel[0] = s < 60 ? 0.3 : -0.3;
      d->qvel[1] = 0.01 * std::sin(s);
      d->qvel[2] = 0.2;
    }
    mj_step(dynamic.get(), a.get());
    mj_step(predefined.get(), b.get());
    touching += a->ncon > 0;
    ASSERT_EQ(a->ncon, b->ncon) << "step " << s;
    ASSERT_EQ(std::memcmp(a->qpos, b->qpos, sizeof(mjtNum) * dynamic->nq), 0) << "step " << s;
    ASSERT_EQ(std::memcmp(a->qvel, b->qvel, sizeof(mjtNum) * dynamic->nv), 0) << "step " << s;
  }
  EXPECT_GT(touching, 40);  // pressed against a wall for most of both halves
}

}  // namespace
}  // namespace swarmsense
