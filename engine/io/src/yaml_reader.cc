#include "glissade/io/yaml_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace glissade {

YamlField YamlField::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "file", path, "a readable YAML file");
  std::stringstream text;
  text << in.rdbuf();
  return loadString(text.str(), path);
}

YamlField YamlField::loadString(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, e.mark.line + 1, "syntax", e.msg, "valid YAML");
  }
  if (!root.IsMap()) throw InputError(name, 1, "document", "", "a mapping of fields");
  return YamlField(root, name, "", 1);
}

YamlField::YamlField(YAML::Node node, std::string file, std::string field, int line)
    : node_(std::move(node)), file_(std::move(file)), field_(std::move(field)), line_(line) {}

bool YamlField::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlField YamlField::operator[](const std::string& key) const {
  const std::string name = field_.empty() ? key : field_ + "." + key;
  if (!node_.IsMap()) fail("a mapping with field '" + key + "'");
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) throw InputError(file_, line_, name, "", "a value");
  return YamlField(child, file_, name, child.Mark().line + 1);
}

YamlField YamlField::at(std::size_t i) const {
  if (!node_.IsSequence()) fail("a sequence");
  YAML::Node child = node_[i];
  return YamlField(child, file_, field_ + "[" + std::to_string(i) + "]", child.Mark().line + 1);
}

std::size_t YamlField::size() const {
  if (!node_.IsSequence()) fail("a sequence");
  return node_.size();
}

std::vector<std::string> YamlField::keys() const {
  if (!node_.IsMap()) fail("a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw InputError(file_, kv.first.Mark().line + 1, field_, "(a mapping)", "a plain key");
    }
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void YamlField::expectKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("a mapping");
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      throw InputError(file_, kv.first.Mark().line + 1, field_.empty() ? "key" : field_,
                       "(a mapping)", "a plain key");
    }
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(file_, kv.first.Mark().line + 1, field_.empty() ? key : field_ + "." + key,
                       key, "one of the known fields (" + list + ")");
    }
  }
}

std::string YamlField::valueText() const {
  if (node_.IsScalar()) return node_.Scalar();
  if (node_.IsSequence()) return "(a sequence)";
  if (node_.IsMap()) return "(a mapping)";
  return "";
}

void YamlField::fail(const std::string& expected) const {
  throw InputError(file_, line_, field_, valueText(), expected);
}

std::string YamlField::asString() const {
  if (!node_.IsScalar()) fail("a string");
  return node_.Scalar();
}

bool YamlField::asBool() const {
  if (!node_.IsScalar()) fail("true or false");
  const std::string& s = node_.Scalar();
  if (s == "true") return true;
  if (s == "false") return false;
  fail("true or false");
}

int YamlField::asInt() const {
  if (!node_.IsScalar()) fail("an integer");
  const std::string& s = node_.Scalar();
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    fail("an integer");
  }
  if (used != s.size()) fail("an integer");
  return v;
}

double YamlField::asDouble() const {
  if (!node_.IsScalar()) fail("a number");
  const std::string& s = node_.Scalar();
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    fail("a number");
  }
  if (used != s.size() || !std::isfinite(v)) fail("a finite number");
  return v;
}

double YamlField::asAngle() const {
  if (!node_.IsScalar()) fail("an angle (radians, or \"X deg\")");
  const std::string& s = node_.Scalar();
  const std::string suffix = " deg";
  if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) {
    YAML::Node number(s.substr(0, s.size() - suffix.size()));
    const double deg = YamlField(number, file_, field_, line_).asDouble();
    return deg * M_PI / 180.0;
  }
  if (s == "pi") return M_PI;
  if (s == "-pi") return -M_PI;
  return asDouble();
}

double YamlField::asDoubleIn(double lo, double hi, const std::string& expected) const {
  const double v = asDouble();
  if (v < lo || v > hi) fail(expected);
  return v;
}

Eigen::VectorXd YamlField::asVector(int n) const {
  if (!node_.IsSequence() || static_cast<int>(node_.size()) != n) {
    fail("a list of " + std::to_string(n) + " numbers");
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = at(i).asAngle();
  return v;
}

Eigen::Vector3d YamlField::asVector3() const { return asVector(3); }

Eigen::Isometry3d YamlField::asPose() const {
  if (!node_.IsMap()) fail("a pose {xyz: [x, y, z], rpy: [roll, pitch, yaw]}");
  expectKeys({"xyz", "rpy"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (has("xyz")) X.translation() = (*this)["xyz"].asVector3();
  if (has("rpy")) {
    const Eigen::Vector3d rpy = (*this)["rpy"].asVector3();
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

}  // namespace glissade
