// Scene assembly: instances with prefixed names, shared defaults/assets, appended elements,
// and the errors for missing or broken model files.
#include "src/physics/mjcf_composer.h"

#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <string>

#include "src/core/input_error.h"
#include "src/physics/mujoco_runtime.h"
#include "tests/test_util.h"

namespace swarmsense {
namespace {

using testing::InputErrorOf;
using testing::TempDir;

constexpr const char* kScene =
    "<mujoco model=\"scene\"><compiler angle=\"radian\"/><option timestep=\"0.01\"/>"
    "<worldbody><geom name=\"floor\" type=\"plane\" size=\"1 1 0.1\"/></worldbody></mujoco>";

// A complete model: a class, a material, a body with a joint and a named geom, an actuator
// naming the joint, a sensor naming a site, and a contact exclusion naming bodies.
constexpr const char* kRobot = R"(<mujoco model="robot">
  <default>
    <default class="shiny"><geom rgba="0 0 1 1"/></default>
  </default>
  <asset>
    <material name="red" rgba="1 0 0 1"/>
  </asset>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <joint name="hinge" type="hinge" axis="0 0 1"/>
      <geom name="shell" class="shiny" type="sphere" size="0.05" material="red"/>
      <site name="tip" pos="0.05 0 0"/>
      <body name="arm" pos="0.1 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom name="arm_geom" type="capsule" size="0.01 0.02"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="motor" joint="hinge" gear="2"/>
    <motor name="elbow_motor" joint="elbow"/>
  </actuator>
  <sensor>
    <framepos name="tip_pos" objtype="site" objname="tip"/>
  </sensor>
  <contact>
    <exclude body1="base" body2="arm"/>
  </contact>
</mujoco>
)";

std::string WriteFile(const TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.path(name);
  std::ofstream(path) << text;
  return path;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(MjcfComposer, TwoInstancesGetPrefixedNamesAndCompile) {
  TempDir dir;
  const std::string robot = WriteFile(dir, "robot.xml", kRobot);
  MjcfComposer scene(kScene, "test scene");
  scene.AddInstance(robot, "a_");
  scene.AddInstance(robot, "b_");
  ModelPtr m = CompileMjcf(scene.Xml(), "composed.xml", "composed");
  ASSERT_NE(m, nullptr);
  // world + 2 x (base, arm)
  EXPECT_EQ(m->nbody, 5);
  const int a_base = mj_name2id(m.get(), mjOBJ_BODY, "a_base");
  const int b_base = mj_name2id(m.get(), mjOBJ_BODY, "b_base");
  EXPECT_GE(a_base, 1);
  EXPECT_GE(b_base, 1);
  EXPECT_NE(a_base, b_base);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_BODY, "base"), -1);  // no unprefixed copy
  // nested bodies, joints, geoms and sites are prefixed too
  EXPECT_EQ(m->body_parentid[mj_name2id(m.get(), mjOBJ_BODY, "a_arm")], a_base);
  EXPECT_EQ(m->body_parentid[mj_name2id(m.get(), mjOBJ_BODY, "b_arm")], b_base);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "a_shell"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "b_arm_geom"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "b_tip"), 0);
  EXPECT_EQ(m->njnt, 4);
  // actuators: one set per instance, each driving its own instance's joint
  ASSERT_EQ(m->nu, 4);
  for (const char* prefix : {"a_", "b_"}) {
    const std::string p = prefix;
    const int motor = mj_name2id(m.get(), mjOBJ_ACTUATOR, (p + "motor").c_str());
    const int elbow = mj_name2id(m.get(), mjOBJ_ACTUATOR, (p + "elbow_motor").c_str());
    ASSERT_GE(motor, 0) << p;
    ASSERT_GE(elbow, 0) << p;
    EXPECT_EQ(m->actuator_trnid[2 * motor],
              mj_name2id(m.get(), mjOBJ_JOINT, (p + "hinge").c_str()));
    EXPECT_EQ(m->actuator_trnid[2 * elbow],
              mj_name2id(m.get(), mjOBJ_JOINT, (p + "elbow").c_str()));
    EXPECT_EQ(m->actuator_gear[6 * motor], 2.0);
    // the sensor watches the instance's own site
    const int sensor = mj_name2id(m.get(), mjOBJ_SENSOR, (p + "tip_pos").c_str());
    ASSERT_GE(sensor, 0) << p;
    EXPECT_EQ(m->sensor_objid[sensor], mj_name2id(m.get(), mjOBJ_SITE, (p + "tip").c_str()));
  }
  EXPECT_EQ(m->nexclude, 2);
  // defaults and assets once: one material, one class (MuJoCo would reject a repeated name)
  const std::string xml = scene.Xml();
  EXPECT_EQ(Count(xml, "<material "), 1u);
  EXPECT_EQ(Count(xml, "class=\"shiny\">"), 1u);  // the <default class="shiny"> element
  EXPECT_EQ(m->nmat, 1);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_MATERIAL, "red"), 0);  // shared names stay unprefixed
  // both shells use the shared class and material
  for (const char* name : {"a_shell", "b_shell"}) {
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, name);
    EXPECT_EQ(m->geom_matid[g], 0) << name;
  }
  // the scene's own parts are untouched
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  // and it simulates
  DataPtr d = MakeData(m.get());
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  testing::ExpectNoMujocoWarnings(d.get());
}

// A robot whose base has a colliding shell, two decorative geoms (one named by a contact
// pair), a non-colliding geom that weighs, a geom that collides but weighs nothing, and an arm
// with a decorative geom of its own.
constexpr const char* kDecoratedRobot = R"(<mujoco model="decorated">
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom name="shell" type="sphere" size="0.05" mass="1"/>
      <geom name="badge" type="box" size="0.01 0.01 0.01" contype="0" conaffinity="0" mass="0"/>
      <geom name="paired" type="box" size="0.01 0.01 0.01" contype="0" conaffinity="0" mass="0"/>
      <geom name="ballast" type="box" size="0.01 0.01 0.01" contype="0" conaffinity="0" mass="0.5"/>
      <geom name="bumper" type="box" size="0.01 0.01 0.01" mass="0"/>
      <site name="tip" pos="0.05 0 0"/>
      <body name="arm" pos="0.1 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom name="arm_geom" type="capsule" size="0.01 0.02" mass="0.1"/>
        <geom name="arm_stripe" type="box" size="0.01 0.01 0.01" contype="0" conaffinity="0" mass="0"/>
      </body>
    </body>
  </worldbody>
  <contact>
    <pair geom1="paired" geom2="shell"/>
  </contact>
</mujoco>
)";

TEST(MjcfComposer, PhysicsOnlyInstancesLoseExactlyTheirUnnamedDecorativeGeoms) {
  TempDir dir;
  const std::string robot = WriteFile(dir, "decorated.xml", kDecoratedRobot);
  MjcfComposer scene(kScene, "test scene");
  scene.AddInstance(robot, "a_");
  scene.AddInstance(robot, "b_", MjcfComposer::Parts::kPhysicsOnly);
  ModelPtr m = CompileMjcf(scene.Xml(), "composed.xml", "composed");
  // a_ whole (7 geoms), b_ without badge and arm_stripe (5), and the floor
  EXPECT_EQ(m->ngeom, 1 + 7 + 5);
  for (const char* name :
       {"a_badge", "a_arm_stripe", "b_shell", "b_paired", "b_ballast", "b_bumper", "b_arm_geom"})
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, name), 0) << name;
  for (const char* name : {"b_badge", "b_arm_stripe"})
    EXPECT_EQ(mj_name2id(m.get(), mjOBJ_GEOM, name), -1) << name;
  // the model's own site, bodies and joints stay; masses and inertias are the same
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "b_tip"), 0);
  EXPECT_EQ(m->nbody, 5);
  EXPECT_EQ(m->njnt, 4);
  for (const char* body : {"base", "arm"}) {
    const int a = mj_name2id(m.get(), mjOBJ_BODY, (std::string("a_") + body).c_str());
    const int b = mj_name2id(m.get(), mjOBJ_BODY, (std::string("b_") + body).c_str());
    EXPECT_EQ(m->body_mass[a], m->body_mass[b]) << body;
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(m->body_inertia[3 * a + k], m->body_inertia[3 * b + k]) << body;
  }
  EXPECT_DOUBLE_EQ(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "b_base")],
                   1.5);  // shell + ballast
}

TEST(MjcfComposer, EmptyPrefixKeepsNames) {
  TempDir dir;
  const std::string robot = WriteFile(dir, "robot.xml", kRobot);
  MjcfComposer scene(kScene, "test scene");
  scene.AddInstance(robot, "");
  ModelPtr m = CompileMjcf(scene.Xml(), "composed.xml", "composed");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "base"), 1);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_ACTUATOR, "motor"), 0);
}

TEST(MjcfComposer, AppendToBodyAddsASite) {
  TempDir dir;
  const std::string robot = WriteFile(dir, "robot.xml", kRobot);
  MjcfComposer scene(kScene, "test scene");
  scene.AddInstance(robot, "a_");
  scene.AddInstance(robot, "b_");
  scene.AppendToBody("b_base",
                     "<site name=\"b_eye\" pos=\"0.02 0.03 0.04\"/>"
                     "<site name=\"b_ear\" pos=\"0 0 0.05\"/>");
  scene.AppendToBody("a_arm", "<site name=\"a_hand\" pos=\"0.01 0 0\"/>");  // nested body
  ModelPtr m = CompileMjcf(scene.Xml(), "composed.xml", "composed");
  const int eye = mj_name2id(m.get(), mjOBJ_SITE, "b_eye");
  const int ear = mj_name2id(m.get(), mjOBJ_SITE, "b_ear");
  const int hand = mj_name2id(m.get(), mjOBJ_SITE, "a_hand");
  ASSERT_GE(eye, 0);
  ASSERT_GE(ear, 0);
  ASSERT_GE(hand, 0);
  EXPECT_EQ(m->site_bodyid[eye], mj_name2id(m.get(), mjOBJ_BODY, "b_base"));
  EXPECT_EQ(m->site_bodyid[ear], mj_name2id(m.get(), mjOBJ_BODY, "b_base"));
  EXPECT_EQ(m->site_bodyid[hand], mj_name2id(m.get(), mjOBJ_BODY, "a_arm"));
  EXPECT_DOUBLE_EQ(m->site_pos[3 * eye + 0], 0.02);
  EXPECT_DOUBLE_EQ(m->site_pos[3 * eye + 1], 0.03);
  EXPECT_DOUBLE_EQ(m->site_pos[3 * eye + 2], 0.04);
  EXPECT_EQ(m->nsite, 2 + 3);  // the two "tip" sites and the three new ones
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_SITE, "a_eye"), -1);
}

TEST(MjcfComposer, AppendToMissingBodyIsAnInputError) {
  TempDir dir;
  MjcfComposer scene(kScene, "my scene");
  scene.AddInstance(WriteFile(dir, "robot.xml", kRobot), "a_");
  // not prefixed: no such body
  const std::string message =
      InputErrorOf([&] { scene.AppendToBody("base", "<site name=\"s\"/>"); });
  EXPECT_NE(message.find("'base'"), std::string::npos) << message;
  EXPECT_NE(message.find("my scene"), std::string::npos) << message;
}

TEST(MjcfComposer, MissingModelFileIsAnInputErrorNamingThePath) {
  TempDir dir;
  const std::string path = dir.path("no_such_robot.xml");
  MjcfComposer scene(kScene, "test scene");
  const std::string message = InputErrorOf([&] { scene.AddInstance(path, "a_"); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
}

TEST(MjcfComposer, NonXmlModelFileIsAnInputErrorWithALineNumber) {
  TempDir dir;
  // line 4 closes an element that is not open
  const std::string path = WriteFile(dir, "broken.xml",
                                     "<mujoco>\n"
                                     "  <worldbody>\n"
                                     "    <body name=\"base\">\n"
                                     "  </worldbody>\n"
                                     "</mujoco>\n");
  MjcfComposer scene(kScene, "test scene");
  const std::string message = InputErrorOf([&] { scene.AddInstance(path, "a_"); });
  // "<path>:<line>: not valid XML: ..."
  ASSERT_EQ(message.rfind(path + ":", 0), 0u) << message;
  const std::string rest = message.substr(path.size() + 1);
  ASSERT_FALSE(rest.empty());
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(rest[0]))) << message;
  const int line = std::stoi(rest);
  EXPECT_GE(line, 3) << message;
  EXPECT_LE(line, 5) << message;
}

TEST(MjcfComposer, PlainTextModelFileIsAnInputErrorWithALineNumber) {
  TempDir dir;
  const std::string path = WriteFile(dir, "notes.xml", "just some words\nand <more\n");
  MjcfComposer scene(kScene, "test scene");
  const std::string message = InputErrorOf([&] { scene.AddInstance(path, "a_"); });
  ASSERT_EQ(message.rfind(path + ":", 0), 0u) << message;
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(message[path.size() + 1]))) << message;
}

TEST(MjcfComposer, XmlWithoutMujocoRootIsAnInputError) {
  TempDir dir;
  const std::string path = WriteFile(dir, "other.xml", "<robot><link name=\"x\"/></robot>");
  MjcfComposer scene(kScene, "test scene");
  const std::string message = InputErrorOf([&] { scene.AddInstance(path, "a_"); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("<mujoco>"), std::string::npos) << message;
}

TEST(MjcfComposer, BadSceneIsAnInputErrorNamingTheSource) {
  EXPECT_THROW(MjcfComposer("<mujoco><worldbody></mujoco>", "bad scene"), InputError);
  const std::string message = InputErrorOf([] { MjcfComposer("<notmujoco/>", "the skeleton"); });
  EXPECT_NE(message.find("the skeleton"), std::string::npos) << message;
}

}  // namespace
}  // namespace swarmsense
