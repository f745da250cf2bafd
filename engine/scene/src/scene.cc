#include "glissade/scene/scene.h"

#include <filesystem>

#include <Eigen/Eigenvalues>

#include "glissade/io/input_error.h"
#include "glissade/io/yaml_reader.h"
#include "glissade/scan/obstacle_limits.h"
#include "glissade/scene/robot_file.h"

namespace glissade {
namespace {

ObstacleModel readObstacle(const YamlField& f) {
  f.expectKeys({"name", "shape", "half_extents", "size", "radius", "length", "points", "margin",
                "pose", "protected", "path", "note"});
  ObstacleModel o;
  o.name = f["name"].asString();
  const std::string shape = f["shape"].asString();
  auto positive = [](const YamlField& g, const char* what) {
    return g.asDoubleIn(1e-5, 100.0, std::string("a positive ") + what + " in metres");
  };
  if (shape == "box") {
    o.shape = ObstacleShape::kBox;
    if (f.has("size")) {
      o.half_extents = 0.5 * f["size"].asVector3();
    } else {
      o.half_extents = f["half_extents"].asVector3();
    }
    if (o.half_extents.minCoeff() <= 0) f[f.has("size") ? "size" : "half_extents"].fail("positive extents");
  } else if (shape == "sphere") {
    o.shape = ObstacleShape::kSphere;
    o.radius = positive(f["radius"], "radius");
  } else if (shape == "cylinder" || shape == "capsule") {
    o.shape = shape == "cylinder" ? ObstacleShape::kCylinder : ObstacleShape::kCapsule;
    o.radius = positive(f["radius"], "radius");
    o.length = positive(f["length"], "length");
  } else if (shape == "hull") {
    o.shape = ObstacleShape::kHull;
    const YamlField pts = f["points"];
    if (pts.size() < 4) pts.fail("at least 4 points spanning a volume");
    for (std::size_t i = 0; i < pts.size(); ++i) o.points.push_back(pts.at(i).asVector3());
    // the points must span a volume, and the margin be within the limit (obstacle_limits.h:
    // the scan pipeline checks what it writes against the same)
    if (!hullSpansVolume(o.points)) pts.fail("at least 4 points spanning a volume (these are coplanar)");
    if (f.has("margin")) o.margin = f["margin"].asDoubleIn(0.0, kMostHullMargin, "a margin in [0, 0.1] m");
  } else {
    f["shape"].fail("box, sphere, cylinder, capsule or hull");
  }
  if (f.has("pose")) o.X_W_O = f["pose"].asPose();
  if (f.has("protected")) o.is_protected = f["protected"].asBool();
  return o;
}

ObstaclePath readPath(const YamlField& f, int obstacle, const Eigen::Isometry3d& X_W_O) {
  f.expectKeys({"keyframes", "loop"});
  ObstaclePath path;
  path.obstacle = obstacle;
  path.loop = f.has("loop") && f["loop"].asBool();
  const YamlField keys = f["keyframes"];
  if (keys.size() < 2) keys.fail("at least 2 keyframes");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const YamlField k = keys.at(i);
    k.expectKeys({"t", "xyz", "rpy"});
    const double t = k["t"].asDoubleIn(0.0, 1e6, "a time in [0, 1e6] s");
    if (!path.times.empty() && t <= path.times.back()) k["t"].fail("times increasing along the path");
    Eigen::Isometry3d X = X_W_O;
    if (k.has("xyz")) X.translation() = k["xyz"].asVector3();
    if (k.has("rpy")) {
      YAML::Node pose;
      pose["rpy"] = k.node()["rpy"];
      X.linear() = YamlField(pose, k.file(), k.field(), k.line()).asPose().linear();
    }
    path.times.push_back(t);
    path.poses.push_back(X);
  }
  if (path.loop) {
    // a loop that does not close would jump back: an obstacle moving at jump / 0 m/s
    const Eigen::Isometry3d& a = path.poses.front();
    const Eigen::Isometry3d& b = path.poses.back();
    if ((a.translation() - b.translation()).norm() > 1e-9 ||
        Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() > 1e-9) {
      keys.at(keys.size() - 1).fail("a last keyframe equal to the first on a looping path");
    }
  }
  return path;
}

ProtectionZone readZone(const YamlField& f) {
  f.expectKeys({"name", "region", "half_extents", "size", "radius", "pose", "forbid", "normals"});
  ProtectionZone z;
  z.name = f["name"].asString();
  const std::string region = f["region"].asString();
  if (region == "box") {
    z.region = ZoneRegion::kBox;
    z.half_extents = f.has("size") ? Eigen::Vector3d(0.5 * f["size"].asVector3())
                                   : Eigen::Vector3d(f["half_extents"].asVector3());
    if (z.half_extents.minCoeff() <= 0) f[f.has("size") ? "size" : "half_extents"].fail("positive extents");
  } else if (region == "sphere") {
    z.region = ZoneRegion::kSphere;
    z.radius = f["radius"].asDoubleIn(1e-4, 100.0, "a positive radius in metres");
  } else {
    f["region"].fail("box or sphere");
  }
  if (f.has("pose")) z.X_W_Z = f["pose"].asPose();
  if (f.has("forbid")) {
    // shorthand: forbid components outright (both signs)
    const char* names[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    const YamlField forbid = f["forbid"];
    for (std::size_t i = 0; i < forbid.size(); ++i) {
      const std::string c = forbid.at(i).asString();
      int axis = -1;
      for (int k = 0; k < 6; ++k) {
        if (c == names[k]) axis = k;
      }
      if (axis < 0) forbid.at(i).fail("one of vx, vy, vz, wx, wy, wz");
      Vector6d n = Vector6d::Zero();
      n[axis] = 1.0;
      z.normals.push_back(n);
      z.normals.push_back(-n);
    }
  }
  if (f.has("normals")) {
    const YamlField normals = f["normals"];
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const Eigen::VectorXd n = normals.at(i).asVector(6);
      if (n.norm() < 1e-9) normals.at(i).fail("a non-zero 6-D normal");
      z.normals.push_back(n.normalized());
    }
  }
  if (z.normals.empty()) f.fail("a zone with `forbid` or `normals`");
  return z;
}

TaskTarget readTarget(const YamlField& f) {
  f.expectKeys({"name", "position", "tolerance", "orientation", "angle_tolerance", "note"});
  TaskTarget t;
  t.name = f["name"].asString();
  t.p_W = f["position"].asVector3();
  if (f.has("tolerance")) t.tolerance = f["tolerance"].asDoubleIn(1e-4, 10.0, "a tolerance in metres");
  if (f.has("orientation")) {
    t.has_orientation = true;
    t.R_W = Eigen::Quaterniond(f["orientation"].asPose().linear());
    t.angle_tolerance = f["angle_tolerance"].asAngle();
    if (!(t.angle_tolerance > 0)) f["angle_tolerance"].fail("a positive angle");
  }
  return t;
}

void readLimitations(const YamlField& f, LimitationOptions* o) {
  f.expectKeys({"activation", "activation_distance", "activation_angle", "geometry", "clearance",
                "joint_limit_normal", "conditioning"});
  if (f.has("activation")) {
    const std::string a = f["activation"].asString();
    if (a == "fixed") {
      o->activation = ActivationMode::kFixed;
    } else if (a == "automatic") {
      o->activation = ActivationMode::kAutomatic;
    } else {
      f["activation"].fail("fixed or automatic");
    }
  }
  if (f.has("activation_distance")) {
    o->activation_distance = f["activation_distance"].asDoubleIn(1e-4, 1.0, "a distance in [1e-4, 1] m");
  }
  if (f.has("activation_angle")) {
    o->activation_angle = f["activation_angle"].asAngle();
    if (!(o->activation_angle > 0)) f["activation_angle"].fail("a positive angle");
  }
  if (f.has("geometry")) {
    const std::string g = f["geometry"].asString();
    if (g == "capsules") {
      o->geometry = ArmGeometry::kCapsules;
    } else if (g == "points") {
      o->geometry = ArmGeometry::kPoints;
    } else {
      f["geometry"].fail("capsules or points");
    }
  }
  if (f.has("clearance")) o->clearance = f["clearance"].asDoubleIn(0.0, 0.5, "a clearance in [0, 0.5] m");
  if (f.has("joint_limit_normal")) {
    const std::string n = f["joint_limit_normal"].asString();
    if (n == "exact") {
      o->joint_limit_normal = JointLimitNormal::kExact;
    } else if (n == "thesis") {
      o->joint_limit_normal = JointLimitNormal::kThesis;
    } else {
      f["joint_limit_normal"].fail("exact or thesis");
    }
  }
  if (f.has("conditioning")) o->conditioning_limitation = f["conditioning"].asBool();
}

// A path written in `file`, relative to that file's directory.
std::string besideFile(const YamlField& file, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(file.file()).parent_path() / p).string();
}

// A `scans:` entry: the recipe of a scan, its input beside the file that names it.
ScanRecipe readScanRecipe(const YamlField& f) {
  f.expectKeys({"name", "input", "scale", "up", "rpy", "translate", "crop", "min_piece",
                "outliers", "parts", "max_vertices", "concavity", "decimate", "max_margin",
                "part_budget", "max_size", "protected", "note"});
  ScanRecipe r;
  const YamlField input = f["input"];
  r.input = besideFile(f, input.asString());
  if (!isFile(r.input)) input.fail("a scan file (mesh or point cloud) beside " + f.file());
  if (f.has("scale")) r.scale = f["scale"].asDoubleIn(kLeastScanScale, kMostScanScale, "a factor in [1e-6, 1e6] m per unit");
  if (f.has("up")) {
    const std::string up = f["up"].asString();
    if (up != "z" && up != "y") f["up"].fail("z or y");
    r.up = up[0];
  }
  if (f.has("rpy")) r.rpy = f["rpy"].asVector3();
  if (f.has("translate")) r.p_B = f["translate"].asVector3();
  if (f.has("crop")) {
    const Eigen::VectorXd c = f["crop"].asVector(6);
    if ((c.head<3>().array() >= c.tail<3>().array()).any()) {
      f["crop"].fail("xmin ymin zmin xmax ymax zmax with each min below its max [m]");
    }
    r.crop = true;
    r.crop_B = Eigen::AlignedBox3d(c.head<3>(), c.tail<3>());
  }
  if (f.has("min_piece")) r.min_piece = f["min_piece"].asDoubleIn(0.0, 0.999, "a fraction in [0, 1)");
  if (f.has("outliers")) {
    const YamlField o = f["outliers"];
    if (o.isScalar()) {
      if (o.asBool()) o.fail("false, or a map with neighbours and sigmas");
      r.outliers.neighbours = 0;
    } else {
      o.expectKeys({"neighbours", "sigmas"});
      if (o.has("neighbours")) {
        r.outliers.neighbours = o["neighbours"].asInt();
        if (r.outliers.neighbours < 0 || r.outliers.neighbours > 1000) o["neighbours"].fail("0 (off) to 1000");
      }
      if (o.has("sigmas")) r.outliers.sigmas = o["sigmas"].asDoubleIn(0.1, 100.0, "a number of SDs in [0.1, 100]");
    }
  }
  DecompositionOptions& d = r.decomposition;
  auto count = [&f](const char* key, int lo, int hi, int* value) {
    if (!f.has(key)) return;
    *value = f[key].asInt();
    if (*value < lo || *value > hi) {
      f[key].fail("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  count("parts", 1, kMostScanParts, &d.max_parts);
  count("max_vertices", kLeastHullVertices, kMostHullVertices, &d.max_hull_vertices);
  count("decimate", kLeastDecimation, kMostDecimation, &d.decimate_to_triangles);
  if (f.has("concavity")) d.concavity = f["concavity"].asDoubleIn(1e-6, 1.0, "a fraction of the diagonal in (0, 1]");
  if (f.has("max_margin")) r.max_margin = f["max_margin"].asDoubleIn(1e-6, kMostHullMargin, "a margin in (0, 0.1] m");
  count("part_budget", 1, kMostScanParts, &r.part_budget);
  if (f.has("max_size")) r.max_size = f["max_size"].asDoubleIn(1e-3, kMostScanSize, "a size in (0, 1000] m");
  return r;
}

// What a scene or fragment file reads while it walks its own and its fragments' surroundings.
struct SceneReading {
  Scene* scene;
  std::vector<std::string> chain;  // canonical paths of the files being read, outermost first
};

void addObstacle(const YamlField& where, ObstacleModel obstacle, Scene* scene,
                 const std::string& expected = "a name no other obstacle has") {
  for (const ObstacleModel& other : scene->obstacles) {
    if (other.name == obstacle.name) where.fail(expected);
  }
  scene->obstacles.push_back(std::move(obstacle));
}

// Reads obstacles, zones, scans and scan meshes of a scene or fragment file `root`, and those of
// the fragments it includes (before its own).
void readSurroundings(const YamlField& root, SceneReading* reading) {
  Scene& scene = *reading->scene;
  if (root.has("include")) {
    const YamlField include = root["include"];
    for (std::size_t i = 0; i < include.size(); ++i) {
      const YamlField entry = include.at(i);
      const std::string file = besideFile(entry, entry.asString());
      if (!isFile(file)) entry.fail("a fragment file, relative to " + root.file());
      const std::string canonical = std::filesystem::canonical(file).string();
      for (const std::string& open : reading->chain) {
        if (open == canonical) entry.fail("a fragment that does not include itself (a cycle)");
      }
      const YamlField fragment = YamlField::loadFile(file);
      fragment.expectKeys({"fragment", "description", "obstacles", "zones", "scans", "scan_mesh",
                           "include"});
      scene.fragments.push_back(file);
      reading->chain.push_back(canonical);
      readSurroundings(fragment, reading);
      reading->chain.pop_back();
    }
  }
  // the cleaned scan the obstacles came from (shown, never collided with), beside the file
  if (root.has("scan_mesh")) {
    const YamlField mesh = root["scan_mesh"];
    const std::string p = besideFile(mesh, mesh.asString());
    if (!isFile(p)) mesh.fail("a mesh file next to the scene (written by glissade scan)");
    scene.scan_meshes.push_back(p);
  }
  if (root.has("obstacles")) {
    const YamlField obstacles = root["obstacles"];
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const YamlField o = obstacles.at(i);
      addObstacle(o["name"], readObstacle(o), &scene);
      if (o.has("path")) {
        scene.paths.push_back(readPath(o["path"], static_cast<int>(scene.obstacles.size()) - 1,
                                       scene.obstacles.back().X_W_O));
      }
    }
  }
  if (root.has("scans")) {
    const YamlField scans = root["scans"];
    for (std::size_t i = 0; i < scans.size(); ++i) {
      const YamlField f = scans.at(i);
      SceneScan s;
      s.name = f["name"].asString();
      s.recipe = readScanRecipe(f);
      s.is_protected = !f.has("protected") || f["protected"].asBool();
      s.name_field = f["name"].location();
      s.input_field = f["input"].location();
      s.first_obstacle = static_cast<int>(scene.obstacles.size());
      scene.scans.push_back(std::move(s));
    }
  }
  if (root.has("zones")) {
    const YamlField zones = root["zones"];
    for (std::size_t i = 0; i < zones.size(); ++i) scene.zones.push_back(readZone(zones.at(i)));
  }
}

}  // namespace

bool TaskTarget::reachedBy(const Eigen::Isometry3d& X_W_E) const {
  if ((X_W_E.translation() - p_W).norm() > tolerance) return false;
  if (!has_orientation) return true;
  const Eigen::Quaterniond R(X_W_E.linear());
  return R.angularDistance(R_W) <= angle_tolerance;
}

Eigen::Isometry3d ObstaclePath::poseAt(double t) const {
  const double start = times.front(), end = times.back();
  if (loop && t > end) t = start + std::fmod(t - start, end - start);
  if (t <= start) return poses.front();
  if (t >= end) return poses.back();
  std::size_t k = 1;
  while (times[k] < t) ++k;
  const double s = (t - times[k - 1]) / (times[k] - times[k - 1]);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1 - s) * poses[k - 1].translation() + s * poses[k].translation();
  X.linear() = Eigen::Quaterniond(poses[k - 1].linear())
                   .slerp(s, Eigen::Quaterniond(poses[k].linear()))
                   .toRotationMatrix();
  return X;
}

Eigen::Vector3d ObstaclePath::velocityAt(double t) const {
  const double h = 1e-4;
  return (poseAt(t + h).translation() - poseAt(t - h).translation()) / (2 * h);
}

Eigen::Vector3d ObstaclePath::angularVelocityAt(double t) const {
  const double h = 1e-4;
  const Eigen::AngleAxisd d(poseAt(t + h).linear() * poseAt(t - h).linear().transpose());
  return d.angle() * d.axis() / (2 * h);
}

Scene loadScene(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  root.expectKeys({"name", "description", "robot", "start", "control_rate", "limitations",
                   "obstacles", "zones", "task", "scan_mesh", "scans", "include"});
  Scene scene;
  scene.source = path;
  scene.name = root["name"].asString();
  if (root.has("description")) scene.description = root["description"].asString();
  // the robot: a path relative to the scene file, or a name under assets/robots/ (NAME.yaml,
  // NAME.urdf or a file name there); or {file: ..., base: LINK, tip: LINK, joints: {NAME: q},
  // task_space: twist|translation} choosing a URDF's chain, the positions of the joints below
  // its tip and what the operator commands
  const YamlField robot = root["robot"];
  UrdfOptions chain;
  // (copied, never assigned: assigning a YAML::Node writes into the tree it refers to)
  if (robot.isMap()) robot.expectKeys({"file", "base", "tip", "joints", "task_space"});
  const YamlField robot_file = robot.isMap() ? robot["file"] : robot;
  if (robot.isMap()) {
    if (robot.has("base")) chain.base_link = robot["base"].asString();
    if (robot.has("tip")) chain.tip_link = robot["tip"].asString();
    if (robot.has("task_space")) {
      const std::string task = robot["task_space"].asString();
      if (task != "twist" && task != "translation") robot["task_space"].fail("twist or translation");
      if (std::filesystem::path(robot_file.asString()).extension() != ".urdf") {
        robot["task_space"].fail("a URDF robot (a YAML robot states its own task_space)");
      }
      chain.task_space = task == "twist" ? TaskSpace::kTwist : TaskSpace::kTranslation;
    }
    if (robot.has("joints")) {
      const YamlField joints = robot["joints"];
      if (!joints.isMap()) joints.fail("a map of joint names to positions [rad or m]");
      for (const std::string& name : joints.keys()) chain.joint_positions[name] = joints[name].asDouble();
    }
  }
  std::string robot_path = robot_file.asString();
  const std::filesystem::path relative = std::filesystem::path(path).parent_path() / robot_path;
  if (isFile(relative.string())) {
    robot_path = relative.string();
  } else {
    try {
      robot_path = resolveRobotPath(robot_path);
    } catch (const InputError&) {
      robot_file.fail("a robot name in assets/robots/ or a robot file");  // with the scene's line
    }
  }
  scene.robot = loadRobotFile(robot_path, chain);
  const int n = scene.robot.dof();
  const YamlField start = root["start"];
  const Eigen::VectorXd q = start.asVector(n);
  scene.q_start = q;
  for (int i = 0; i < n; ++i) {
    const JointModel& j = scene.robot.joints[i];
    if (!j.continuous && (q[i] < j.q_min || q[i] > j.q_max)) {
      start.at(i).fail("a position within joint " + std::to_string(i + 1) + "'s limits [" +
                       std::to_string(j.q_min) + ", " + std::to_string(j.q_max) + "] " +
                       (j.type == JointType::kPrismatic ? "m" : "rad"));
    }
  }
  if (root.has("control_rate")) {
    scene.control_rate = root["control_rate"].asDoubleIn(10.0, 10000.0, "a rate in [10, 10000] Hz");
  }
  scene.limitations.period = scene.period();
  if (root.has("limitations")) readLimitations(root["limitations"], &scene.limitations);
  SceneReading reading{&scene, {std::filesystem::canonical(path).string()}};
  readSurroundings(root, &reading);
  if (root.has("task")) {
    const YamlField task = root["task"];
    for (std::size_t i = 0; i < task.size(); ++i) {
      scene.task.push_back(readTarget(task.at(i)));
      if (scene.task.back().has_orientation && scene.robot.task_space != TaskSpace::kTwist) {
        task.at(i)["orientation"].fail("no orientation for a translation-only robot");
      }
    }
  }
  return scene;
}

std::string resolveScenePath(const std::string& name_or_path) {
  if (isFile(name_or_path)) {
    return name_or_path;
  }
  const std::string candidate = assetDirectory() + "/scenes/" + name_or_path + ".yaml";
  if (isFile(candidate)) return candidate;
  throw InputError("scene: " + name_or_path + ": expected a scene file or a name in " +
                   assetDirectory() + "/scenes/");
}

}  // namespace glissade
