// Explicit contact pairs in place of MuJoCo's broadphase, where they give the same contacts.
//
// MuJoCo 2.2.2 finds candidate body pairs each step by sweep and prune along the main axis of
// the bodies' positions, with a 3 x 3 eigen-decomposition every step; in a scene with a single
// moving body (experiment A's robot among the walls) that broadphase costs more than all the
// contacts it finds. With collision="predefined" MuJoCo tests only <pair>s instead. The pairs
// written here are exactly those the broadphase would test (the world's geoms against the one
// moving body's, in MuJoCo's order, where contype and conaffinity let them touch), each with
// the parameters MuJoCo would give their contact (those of the geom of higher priority), so
// every contact, and every trial, is the same bit for bit.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace swarmsense {

// The <contact> section of pairs for `m`, or "" when the pairs could differ from the
// broadphase's: more than one non-world body with geoms that can collide, two touching geoms of
// the same priority (MuJoCo mixes their parameters), margins or gaps, <pair> or <exclude>
// already in the model, contact override on.
std::string PredefinedPairsXml(const mjModel* m);

// `xml` (a <mujoco> scene) with collision="predefined" in its <option> and `pairs` appended.
std::string WithPredefinedPairs(const std::string& xml, const std::string& pairs);

}  // namespace swarmsense
