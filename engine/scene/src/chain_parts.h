// What the readers of robot descriptions (URDF: urdf_robot.cc, MJCF: mjcf_robot.cc) share once
// they have walked their tree: numbers and names in messages, an element's line, merging the
// rigid pieces a glissade link carries, the capsule around a box, collision points along the
// capsules, a coupled joint's limits folded into its leader's, and the checks every chain gets.
// Engine-internal.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "glissade/kinematics/robot_model.h"

namespace glissade::chain_parts {

// A number as messages print it (12 significant digits).
std::string number(double v);
// "a, b, c".
std::string joined(const std::vector<std::string>& names);

// Line (1-based) of the first <TAG ...> element of `text` with name="NAME" (or name='NAME'),
// 0 if there is none.
int elementLine(const std::string& text, const std::string& tag, const std::string& name);

// A piece of a rigid body: mass, centre of mass and inertia about it, in the link's frame.
struct MassPart {
  double mass = 0.0;                                  // [kg]
  Eigen::Vector3d p_L_com = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();    // [kg m^2]
};

// Sets link->mass, p_L_com and I_com to the pieces' total mass, combined centre of mass and
// inertia about it (parallel axes); a single piece is kept exactly.
void mergeMassParts(const std::vector<MassPart>& parts, LinkModel* link);

// The capsule around a box of half extents `h` centred on its frame: along its longest axis,
// wide enough for the cross-section's diagonal (every corner on it).
CapsuleModel boxCapsule(const Eigen::Vector3d& h);

// Collision points along every capsule of every link, at most min(spacing, radius) apart, ends
// included; an InputError naming `path`, the link (the line of its <TAG name=...> in `text`)
// and the capsule's length when one needs more than placeSpheresAlongCapsule places.
void placeCollisionPoints(const std::string& path, const std::string& text, const std::string& tag,
                          double spacing, RobotModel* robot);

// Folds a coupled joint's position limits (c.joint.q_min and q_max, which bound its theta; none
// when continuous) and speed limit into its leader's, so that q[leader] keeps the coupled joint
// within them. An InputError naming `path`, the joint (the line of its <TAG name=...> in
// `text`) and its limits when the leader would have no range left.
void foldCoupledLimits(const std::string& path, const std::string& text, const std::string& tag,
                       const CoupledJointModel& c, JointModel* leader);

// The checks every chain `chain_name` of the file at `path` gets, as a YAML robot does: 1 to
// kMaxDof joints, at least 6 for a twist task and 3 for a translation task.
void checkChain(const std::string& path, const std::string& chain_name, const RobotModel& robot);

}  // namespace glissade::chain_parts
