// Typed, validated access to a YAML document, with file:line in every error.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "glissade/io/input_error.h"

namespace glissade {

// A node of a YAML file together with where it came from, for error messages.
// Numbers that are angles may be written in radians (0.5) or degrees ("30 deg").
class YamlField {
 public:
  // Parses `path`; a missing file or a syntax error is an InputError.
  static YamlField loadFile(const std::string& path);
  // Parses `text` as if it came from `name`.
  static YamlField loadString(const std::string& text, const std::string& name);

  YamlField(YAML::Node node, std::string file, std::string field, int line);

  // True if the mapping has `key`.
  bool has(const std::string& key) const;
  // The value under `key`; an InputError if absent.
  YamlField operator[](const std::string& key) const;
  // The i-th element of a sequence.
  YamlField at(std::size_t i) const;
  // Number of elements of a sequence (an InputError if this is not a sequence).
  std::size_t size() const;
  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }

  // Keys of a mapping, in file order.
  std::vector<std::string> keys() const;
  // Rejects keys not in `allowed` (a typo must not be ignored silently).
  void expectKeys(const std::vector<std::string>& allowed) const;

  std::string asString() const;
  bool asBool() const;
  int asInt() const;
  // A finite real number.
  double asDouble() const;
  // An angle: a number in radians, or a string "X deg".
  double asAngle() const;
  // A finite number within [lo, hi].
  double asDoubleIn(double lo, double hi, const std::string& expected) const;
  // A sequence of exactly n finite numbers.
  Eigen::VectorXd asVector(int n) const;
  Eigen::Vector3d asVector3() const;
  // {xyz: [x,y,z], rpy: [r,p,y]} (both optional): a rigid transform (rpy = fixed-axis X, Y, Z).
  Eigen::Isometry3d asPose() const;

  // An InputError for this field with its value and what was expected.
  [[noreturn]] void fail(const std::string& expected) const;
  // Where this field is, to report an error about it later.
  InputLocation location() const { return {file_, line_, field_, valueText()}; }

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  int line() const { return line_; }
  const YAML::Node& node() const { return node_; }

 private:
  std::string valueText() const;

  YAML::Node node_;
  std::string file_;
  std::string field_;
  int line_ = 0;
};

}  // namespace glissade
