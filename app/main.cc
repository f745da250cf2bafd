// glissade: shared-control teleoperation of robot arms that slide along their limitations.
#include <iostream>

#include <CLI/CLI.hpp>

#include "glissade/engine/input_error.h"
#include "inspect_command.h"

int main(int argc, char** argv) {
  CLI::App app{"glissade: shared-control teleoperation that slides along limitations"};
  app.require_subcommand(1);

  glissade::InspectOptions inspect;
  CLI::App* inspect_cmd =
      app.add_subcommand("inspect", "print the kinematics, distances and limitations at q as JSON");
  inspect_cmd->add_option("--robot", inspect.robot, "robot name in assets/robots/ or a file");
  inspect_cmd->add_option("--q", inspect.q, "joint positions [rad], comma separated")
      ->delimiter(',');
  inspect_cmd->add_option("--command", inspect.command,
                          "a user command to filter [m/s, rad/s], comma separated")
      ->delimiter(',');
  inspect_cmd->add_option("--mode", inspect.mode, "filter mode: off, stop, vsd, tr-tr, tt-rr, qp");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*inspect_cmd) {
      std::cout << glissade::inspect(inspect).dump(2) << "\n";
    }
  } catch (const glissade::InputError& e) {
    std::cerr << "glissade: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
