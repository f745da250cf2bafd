#include "input/gamepad_mapping.h"

#include "glissade/io/input_error.h"
#include "glissade/io/yaml_reader.h"

namespace glissade {
namespace {

constexpr std::array<const char*, kTwistComponentCount> kTwistNames = {"vx", "vy", "vz",
                                                                       "wx", "wy", "wz"};

std::string twistNameList() {
  std::string out;
  for (const char* name : kTwistNames) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

int parseTwistComponent(const std::string& name) {
  for (int i = 0; i < kTwistComponentCount; ++i) {
    if (name == kTwistNames[i]) return i;
  }
  return -1;
}

PadSource axisSource(PadAxis axis, double scale) {
  PadSource s;
  s.kind = PadSource::Kind::kAxis;
  s.axis = axis;
  s.scale = scale;
  return s;
}

PadSource buttonSource(PadButton button, double scale) {
  PadSource s;
  s.kind = PadSource::Kind::kButton;
  s.button = button;
  s.scale = scale;
  return s;
}

// a key given without a value is a mistake, not "the default"
void expectFields(const YamlField& map, const std::vector<std::string>& allowed) {
  map.expectKeys(allowed);
  for (const std::string& key : map.keys()) (void)map[key];  // InputError when null
}

PadButton readButton(const YamlField& field) {
  PadButton button = PadButton::kA;
  if (!field.isScalar() || !parsePadButton(field.asString(), &button)) {
    field.fail("a button (" + padButtonNameList() + ")");
  }
  return button;
}

double readScale(const YamlField& source) {
  return source.has("scale") ? source["scale"].asDoubleIn(-1.0, 1.0, "a scale in [-1, 1]") : 1.0;
}

// {axis: NAME, scale: S} or {button: NAME, scale: S}
PadSource readPadSource(const YamlField& source) {
  if (!source.isMap()) source.fail("a source {axis: NAME, scale: S} or {button: NAME, scale: S}");
  expectFields(source, {"axis", "button", "scale"});
  if (source.has("axis") == source.has("button")) {
    source.fail("exactly one of axis or button");
  }
  if (source.has("axis")) {
    const YamlField name = source["axis"];
    PadAxis axis = PadAxis::kLeftX;
    if (!name.isScalar() || !parsePadAxis(name.asString(), &axis)) {
      name.fail("an axis (" + padAxisNameList() + ")");
    }
    return axisSource(axis, readScale(source));
  }
  return buttonSource(readButton(source["button"]), readScale(source));
}

// {axis: 0..5, scale: S}
SixAxisSource readSixAxisSource(const YamlField& source) {
  if (!source.isMap()) source.fail("a source {axis: 0..5, scale: S}");
  expectFields(source, {"axis", "scale"});
  const YamlField index = source["axis"];
  const int axis = index.asInt();
  if (axis < 0 || axis >= kSixAxisCount) index.fail("an axis index 0 to 5");
  return SixAxisSource{axis, readScale(source)};
}

// twist: {vx: [source, ...], ...}: each component given replaces the default's sources
template <typename Source, typename ReadSource>
void readTwist(const YamlField& twist, std::array<std::vector<Source>, kTwistComponentCount>* out,
               ReadSource readSource) {
  if (!twist.isMap()) twist.fail("a mapping of twist components (" + twistNameList() + ")");
  expectFields(twist, {kTwistNames.begin(), kTwistNames.end()});
  for (const std::string& key : twist.keys()) {
    const YamlField sources = twist[key];
    if (!sources.isSequence()) sources.fail("a list of sources ([] for none)");
    std::vector<Source>& list = (*out)[parseTwistComponent(key)];
    list.clear();
    for (std::size_t i = 0; i < sources.size(); ++i) list.push_back(readSource(sources.at(i)));
  }
}

double readDeadZone(const YamlField& field) {
  return field.asDoubleIn(0.0, 0.9, "a dead zone in [0, 0.9]");
}

double readExpo(const YamlField& field) { return field.asDoubleIn(0.0, 1.0, "an expo in [0, 1]"); }

// a number in (lo, hi]
double readPositive(const YamlField& field, double hi, const std::string& expected) {
  const double v = field.asDouble();
  if (v <= 0.0 || v > hi) field.fail(expected);
  return v;
}

void readActions(const YamlField& actions, PadActions* out) {
  if (!actions.isMap()) actions.fail("a mapping of actions to buttons");
  const std::vector<std::string> names = {"toggle_space", "next_mode", "reset",
                                          "pause",        "slower",    "faster"};
  std::optional<PadButton>* slots[] = {&out->toggle_space, &out->next_mode, &out->reset,
                                       &out->pause,        &out->slower,    &out->faster};
  expectFields(actions, names);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!actions.has(names[i])) continue;
    const YamlField button = actions[names[i]];
    if (button.isScalar() && button.asString() == "none") {
      *slots[i] = std::nullopt;
    } else if (button.isScalar()) {
      PadButton b = PadButton::kA;
      if (!parsePadButton(button.asString(), &b)) {
        button.fail("a button (" + padButtonNameList() + ") or none");
      }
      *slots[i] = b;
    } else {
      button.fail("a button (" + padButtonNameList() + ") or none");
    }
  }
}

void readSixAxis(const YamlField& six, SixAxisMapping* out) {
  if (!six.isMap()) six.fail("a mapping {dead_zone, expo, twist}");
  expectFields(six, {"dead_zone", "expo", "twist"});
  if (six.has("dead_zone")) out->dead_zone = readDeadZone(six["dead_zone"]);
  if (six.has("expo")) out->expo = readExpo(six["expo"]);
  if (six.has("twist")) readTwist(six["twist"], &out->twist, readSixAxisSource);
}

}  // namespace

const char* twistComponentName(int i) {
  return i >= 0 && i < kTwistComponentCount ? kTwistNames[i] : "";
}

const char* toString(CommandSpace space) {
  switch (space) {
    case CommandSpace::kTranslation:
      return "translation";
    case CommandSpace::kRotation:
      return "rotation";
    case CommandSpace::kBoth:
      return "both";
  }
  return "";
}

bool parseCommandSpace(const std::string& name, CommandSpace* space) {
  for (const CommandSpace s :
       {CommandSpace::kTranslation, CommandSpace::kRotation, CommandSpace::kBoth}) {
    if (name == toString(s)) {
      *space = s;
      return true;
    }
  }
  return false;
}

GamepadMapping defaultGamepadMapping() {
  GamepadMapping m;
  // left stick: translation in the horizontal plane (SDL's y points down, so forward is -lefty)
  m.twist[0] = {axisSource(PadAxis::kLeftX, 1.0)};
  m.twist[1] = {axisSource(PadAxis::kLeftY, -1.0)};
  // triggers: up (right) and down (left)
  m.twist[2] = {axisSource(PadAxis::kRightTrigger, 1.0), axisSource(PadAxis::kLeftTrigger, -1.0)};
  // right stick: rotation about the axes the left stick moves along
  m.twist[3] = {axisSource(PadAxis::kRightX, 1.0)};
  m.twist[4] = {axisSource(PadAxis::kRightY, -1.0)};
  // shoulders: rotation about the vertical, right counter-clockwise seen from above
  m.twist[5] = {buttonSource(PadButton::kRightShoulder, 1.0),
                buttonSource(PadButton::kLeftShoulder, -1.0)};
  m.actions.toggle_space = PadButton::kY;
  m.actions.next_mode = PadButton::kX;
  m.actions.reset = PadButton::kBack;
  m.actions.pause = PadButton::kStart;
  m.actions.slower = PadButton::kDpadDown;
  m.actions.faster = PadButton::kDpadUp;
  // a 6-axis joystick: its axes 0..5 are x, y, z, rx, ry, rz in the device's own frame
  m.six_axis.twist[0] = {SixAxisSource{0, 1.0}};
  m.six_axis.twist[1] = {SixAxisSource{1, -1.0}};
  m.six_axis.twist[2] = {SixAxisSource{2, -1.0}};
  m.six_axis.twist[3] = {SixAxisSource{3, 1.0}};
  m.six_axis.twist[4] = {SixAxisSource{4, -1.0}};
  m.six_axis.twist[5] = {SixAxisSource{5, -1.0}};
  return m;
}

GamepadMapping loadGamepadMapping(const std::string& path) {
  const YamlField root = YamlField::loadFile(path);
  expectFields(root, {"twist", "dead_zone", "trigger_dead_zone", "expo", "max_linear_speed",
                   "max_angular_speed", "initial_space", "speed_scale", "actions", "six_axis"});
  GamepadMapping m = defaultGamepadMapping();
  // twist sources
  if (root.has("twist")) readTwist(root["twist"], &m.twist, readPadSource);
  // shaping and limits
  if (root.has("dead_zone")) m.dead_zone = readDeadZone(root["dead_zone"]);
  if (root.has("trigger_dead_zone")) m.trigger_dead_zone = readDeadZone(root["trigger_dead_zone"]);
  if (root.has("expo")) m.expo = readExpo(root["expo"]);
  if (root.has("max_linear_speed")) {
    m.max_linear_speed = readPositive(root["max_linear_speed"], 2.0, "a speed in (0, 2] m/s");
  }
  if (root.has("max_angular_speed")) {
    m.max_angular_speed =
        readPositive(root["max_angular_speed"], 6.0, "an angular speed in (0, 6] rad/s");
  }
  if (root.has("initial_space")) {
    const YamlField space = root["initial_space"];
    if (!space.isScalar() || !parseCommandSpace(space.asString(), &m.initial_space)) {
      space.fail("translation, rotation or both");
    }
  }
  // speed scale steps
  if (root.has("speed_scale")) {
    const YamlField scale = root["speed_scale"];
    if (!scale.isMap()) scale.fail("a mapping {step, min, max}");
    expectFields(scale, {"step", "min", "max"});
    if (scale.has("step")) {
      const YamlField step = scale["step"];
      m.speed_step = step.asDouble();
      if (m.speed_step <= 1.0 || m.speed_step > 4.0) step.fail("a factor in (1, 4]");
    }
    if (scale.has("min")) m.min_speed_scale = readPositive(scale["min"], 1.0, "a scale in (0, 1]");
    if (scale.has("max")) {
      m.max_speed_scale = scale["max"].asDoubleIn(1.0, 10.0, "a scale in [1, 10]");
    }
  }
  // actions and the 6-axis joystick
  if (root.has("actions")) readActions(root["actions"], &m.actions);
  if (root.has("six_axis")) readSixAxis(root["six_axis"], &m.six_axis);
  return m;
}

}  // namespace glissade
