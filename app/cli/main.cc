// glissade: shared-control teleoperation of robot arms that slide along their limitations.
#include <iostream>

#include <CLI/CLI.hpp>

#include "cli/analyze_command.h"
#include "cli/bench_command.h"
#include "cli/export_command.h"
#include "cli/inspect_command.h"
#include "cli/merge_command.h"
#include "cli/render_command.h"
#include "cli/replay_command.h"
#include "cli/run_command.h"
#include "cli/scan_command.h"
#include "cli/stress_command.h"
#include "cli/study_command.h"
#include "glissade/io/input_error.h"
#include "gui/gui_session.h"

int main(int argc, char** argv) {
  CLI::App app{"glissade: shared-control teleoperation that slides along limitations"};
  app.require_subcommand(0, 1);

  glissade::GuiOptions gui;
  bool gui_no_vsync = false;
  CLI::App* gui_cmd = app.add_subcommand(
      "gui", "open the desktop app (the default with no subcommand)");
  gui_cmd->add_option("--scene", gui.scene, "scene name in assets/scenes/ or a file");
  gui_cmd->add_option("--mode", gui.mode, "initial filter mode: off, stop, vsd, tr-tr, tt-rr, qp");
  gui_cmd->add_option("--mapping", gui.mapping, "gamepad mapping file (assets/input/*.yaml)");
  gui_cmd->add_option("--controller-db", gui.controller_db,
                      "SDL game controller database for unknown pads (gamecontrollerdb.txt)");
  gui_cmd->add_option("--virtual-gamepad", gui.virtual_gamepad,
                      "CSV that drives a virtual game controller (t, SDL axis and button names)");
  gui_cmd->add_flag("--operator", gui.synthetic_operator,
                    "let the synthetic operator drive (a demo; a load for timing)");
  gui_cmd->add_option("--seed", gui.seed, "seed of the synthetic operator");
  gui_cmd->add_option("--exit-after", gui.exit_after, "quit after this much simulated time [s]");
  gui_cmd->add_option("--screenshot", gui.screenshot, "write the last frame to this PNG");
  gui_cmd->add_option("--out", gui.out, "directory for summary.json and trace.csv");
  gui_cmd->add_option("--width", gui.width, "window width [px]");
  gui_cmd->add_option("--height", gui.height, "window height [px]");
  gui_cmd->add_flag("--kinematic", gui.kinematic, "integrate joint velocities exactly");
  gui_cmd->add_flag("--no-vsync", gui_no_vsync, "draw frames as fast as possible");
  gui_cmd->add_option("--msaa", gui.msaa,
                      "multisamples for anti-aliasing (0: none; default 4, none in software)")
      ->check(CLI::IsMember({0, 2, 4, 8}));

  glissade::InspectOptions inspect;
  CLI::App* inspect_cmd =
      app.add_subcommand("inspect", "print the kinematics, distances and limitations at q as JSON");
  inspect_cmd->add_option("--scene", inspect.scene, "scene name in assets/scenes/ or a file");
  inspect_cmd->add_option("--robot", inspect.robot, "robot name in assets/robots/ or a file");
  inspect_cmd->add_option("--base", inspect.base, "with --robot: the URDF link (MJCF body) the chain starts at");
  inspect_cmd->add_option("--tip", inspect.tip,
                          "with --robot: the URDF link (MJCF body) the chain ends at (links below it: fixed)");
  inspect_cmd->add_option("--task-space", inspect.task_space,
                          "with --robot: a URDF's or MJCF's task space, twist (>= 6 joints) or translation");
  inspect_cmd->add_option("--q", inspect.q, "joint positions [rad, m for a prismatic joint], comma separated")
      ->delimiter(',');
  inspect_cmd->add_option("--command", inspect.command,
                          "a user command to filter [m/s, rad/s], comma separated")
      ->delimiter(',');
  inspect_cmd->add_option("--mode", inspect.mode, "filter mode: off, stop, vsd, tr-tr, tt-rr, qp");

  glissade::RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "run a scene headless; writes trace.csv and summary.json");
  run_cmd->add_option("--scene", run.scene, "scene name in assets/scenes/ or a file")->required();
  run_cmd->add_option("--mode", run.mode, "filter mode: off, stop, vsd, tr-tr, tt-rr, qp");
  run_cmd->add_option("--input", run.input, "FILE.csv (t,vx,vy,vz,wx,wy,wz) or operator");
  run_cmd->add_option("--duration", run.duration, "simulated time [s] (default: until done)");
  run_cmd->add_option("--seed", run.seed, "seed of the synthetic operator");
  run_cmd->add_option("--out", run.out, "output directory")->required();
  run_cmd->add_flag("--compare", run.compare, "run every mode on the same scene and seed");
  run_cmd->add_flag("--kinematic", run.kinematic, "integrate joint velocities exactly (no dynamics)");
  run_cmd->add_flag("--one-axis", run.one_axis, "the pursuit operator drives one axis at a time");
  run_cmd->add_option("--operator", run.operator_kind,
                      "with --input operator: the operator model, pursuit (default) or human");
  run_cmd->add_option("--human", run.human,
                      "--operator human: NAME=VALUE,... settings of its parameters "
                      "(glissade/sim/human_operator_parameters.h)")
      ->delimiter(',');
  run_cmd->add_option("--render-every", run.render_every,
                      "write OUT/frames/TICK.png (view and panel) every N ticks, headless");
  run_cmd->add_option("--render-width", run.render_width, "frame width [px]")
      ->check(CLI::Range(16, 8192));
  run_cmd->add_option("--render-height", run.render_height, "frame height [px]")
      ->check(CLI::Range(16, 8192));
  run_cmd->add_option("--gl", run.gl, "headless OpenGL: auto (EGL, else OSMesa), egl, osmesa");

  glissade::BenchOptions bench;
  bool bench_json = false;
  CLI::App* bench_cmd = app.add_subcommand("bench", "measure the control tick and the real-time factor");
  bench_cmd->add_option("--duration", bench.duration, "simulated seconds per scene [s]")
      ->check(CLI::Range(0.1, 3600.0));
  bench_cmd->add_option("--seed", bench.seed, "seed of the synthetic operator");
  bench_cmd->add_flag("--json", bench_json, "print JSON instead of a table");
  bench_cmd->add_flag("--render", bench.render, "also time headless PNG frames (view + panel)");
  bench_cmd->add_option("--render-width", bench.render_width, "headless frame width [px]")
      ->check(CLI::Range(16, 8192));
  bench_cmd->add_option("--render-height", bench.render_height, "headless frame height [px]")
      ->check(CLI::Range(16, 8192));
  bench_cmd->add_option("--gl", bench.gl, "headless OpenGL: auto (EGL, else OSMesa), egl, osmesa");

  glissade::RenderCommandOptions render;
  bool render_no_panel = false;
  CLI::App* render_cmd =
      app.add_subcommand("render", "draw one frame of a scene headless (EGL, or OSMesa) into a PNG");
  render_cmd->add_option("--scene", render.scene, "scene name in assets/scenes/ or a file");
  render_cmd->add_option("--q", render.q, "joint positions [rad], comma separated (default: start)")
      ->delimiter(',');
  render_cmd->add_option("--out", render.out, "PNG file to write")->required();
  render_cmd->add_option("--width", render.width, "image width [px]");
  render_cmd->add_option("--height", render.height, "image height [px]");
  render_cmd->add_flag("--no-panel", render_no_panel, "the 3-D view only, without the panel");
  render_cmd->add_flag("--show-scan", render.show_scan,
                       "draw a scanned scene's raw scan under its hulls");
  render_cmd->add_option("--gl", render.gl, "headless OpenGL: auto (EGL, else OSMesa), egl, osmesa");

  glissade::ScanOptions scan;
  bool scan_quiet = false;
  CLI::App* scan_cmd = app.add_subcommand(
      "scan", "a scanned mesh or point cloud to conservative convex obstacles in a scene (HACD)");
  scan_cmd->add_option("input", scan.input, "mesh (PLY, OBJ, STL, OFF) or point cloud (XYZ, PWN, PLY)")
      ->required();
  scan_cmd->add_option("--out", scan.out, "scene (or fragment) file to write")->required();
  scan_cmd->add_flag("--fragment", scan.fragment,
                     "write a scene fragment (obstacles and scan mesh) for scenes to include");
  scan_cmd->add_option("--base-scene", scan.base_scene,
                       "scene whose robot, start, task (and obstacles) the result takes");
  scan_cmd->add_flag("--replace-obstacles", scan.replace_obstacles,
                     "leave out the base scene's obstacles");
  scan_cmd->add_option("--scale", scan.scale, "input units to metres [m per unit]");
  scan_cmd->add_option("--up", scan.up, "the input's up axis: z or y");
  scan_cmd->add_option("--rpy", scan.rpy, "then turn it: roll,pitch,yaw [rad]")->delimiter(',');
  scan_cmd->add_option("--translate", scan.translate, "then move it: x,y,z [m]")->delimiter(',');
  scan_cmd->add_option("--crop", scan.crop, "keep xmin,ymin,zmin,xmax,ymax,zmax [m]")
      ->delimiter(',');
  scan_cmd->add_option("--min-piece", scan.min_piece,
                       "drop disconnected pieces below this fraction of the faces");
  scan_cmd->add_option("--outliers", scan.outlier_neighbours,
                       "point clouds' statistical outlier removal: neighbours looked at (0: off)");
  scan_cmd->add_option("--outlier-sigmas", scan.outlier_sigmas,
                       "outliers lie beyond mean + this many SDs of the neighbour distance");
  scan_cmd->add_option("--parts", scan.parts, "most convex parts");
  scan_cmd->add_option("--max-vertices", scan.max_vertices, "most vertices per part");
  scan_cmd->add_option("--concavity", scan.concavity, "allowed concavity, of the diagonal");
  scan_cmd->add_option("--decimate", scan.decimate, "faces to decimate to first");
  scan_cmd->add_option("--max-margin", scan.max_margin,
                       "split parts until every margin is within this [m] (at most 0.1)");
  scan_cmd->add_option("--part-budget", scan.part_budget, "most parts the splitting may reach");
  scan_cmd->add_option("--max-size", scan.max_size,
                       "refuse a scan larger across than this [m] (wrong units: see --scale)");
  scan_cmd->add_option("--units", scan.units, "the input's units, mm, cm or m (--scale by name)");
  scan_cmd->add_flag("--quiet", scan_quiet, "no progress bar");

  glissade::StudyOptions study;
  CLI::App* study_cmd = app.add_subcommand(
      "study", "run a user-study protocol; --synthetic N runs N synthetic participants headless");
  study_cmd->add_option("protocol", study.protocol, "protocol file or name in assets/studies/")
      ->required();
  study_cmd->add_option("--db", study.db, "study database (default: PROTOCOL_NAME.sqlite)");
  study_cmd->add_option("--participant", study.participant, "participant id (GUI study mode)");
  study_cmd->add_option("--synthetic", study.synthetic, "synthetic participants to run headless");
  study_cmd->add_option("--seed", study.seed, "seed of the synthetic participants");
  study_cmd->add_option("--first-participant", study.first_participant,
                        "number of the first synthetic participant (S01 is 1)");
  study_cmd->add_option("--shard", study.shard,
                        "K/N with --synthetic: only shard K of N of the participants (glissade "
                        "merge joins the shards' databases)");
  study_cmd->add_option("--decimation", study.decimation,
                        "record every k-th tick (1: all, needed to replay)");
  study_cmd->add_option("--timeout", study.timeout, "abort a trial not done by then [s]");
  study_cmd->add_flag("--kinematic", study.kinematic, "integrate joint velocities exactly");
  bool study_no_vsync = false;
  study_cmd->add_option("--order-row", study.order_row,
                        "--participant: row of the condition orders (default: by enrolment, the "
                        "database's first participant is 0)");
  CLI::Option* study_operator =
      study_cmd
          ->add_option("--operator", study.operator_kind,
                       "--participant: the synthetic operator drives and answers (a demo; CI); "
                       "--synthetic: the operator model, pursuit (default) or human")
          ->expected(0, 1);
  study_cmd->add_option("--human", study.human,
                        "--operator human: NAME=VALUE,... settings of the nominal person's "
                        "parameters (glissade/sim/human_operator_parameters.h)")
      ->delimiter(',');
  study_cmd->add_flag("--power", study.power,
                      "power analysis: the synthetic study repeated per size and seed, the share "
                      "of runs with p < 0.05 per test and the effect sizes (--db: its directory)");
  study_cmd->add_option("--participants", study.power_participants,
                        "--power: study sizes, comma separated (e.g. 8,13,20,30)")
      ->delimiter(',');
  study_cmd->add_option("--seeds", study.power_seeds, "--power: runs per size (seeds --seed, +1, ...)");
  study_cmd->add_option("--experimenter-script", study.experimenter_script,
                        "--participant: experimenter actions to play (pause, abort, repeat, key)");
  study_cmd->add_option("--virtual-gamepad", study.virtual_gamepad,
                        "--participant: CSV driving a virtual game controller in each trial (t, SDL "
                        "axis and button names, connected); an automatic experimenter answers (CI)");
  study_cmd->add_option("--mapping", study.mapping, "--participant: gamepad mapping file");
  study_cmd->add_option("--controller-db", study.controller_db,
                        "--participant: SDL game controller database (gamecontrollerdb.txt)");
  study_cmd->add_option("--width", study.width, "--participant: participant window width [px]");
  study_cmd->add_option("--height", study.height, "--participant: participant window height [px]");
  study_cmd->add_flag("--no-vsync", study_no_vsync, "--participant: draw as fast as possible");
  study_cmd->add_option("--msaa", study.msaa, "--participant: multisamples (0, 2, 4, 8)")
      ->check(CLI::IsMember({0, 2, 4, 8}));
  study_cmd->add_option("--screenshot", study.screenshot,
                        "--participant: PNG of the participant's last frame");
  study_cmd->add_option("--experimenter-screenshot", study.experimenter_screenshot,
                        "--participant: PNG of the experimenter's last frame");
  study_cmd->add_option("--db-max-pages", study.db_max_pages,
                        "--participant: let the database grow to this many 4 KiB pages, then fail "
                        "every write as on a full disk (to rehearse one)");
  study_cmd->add_option("--screens", study.screens,
                        "--participant: directory for both windows' screens at each step");

  glissade::StressCommandOptions stress;
  CLI::App* stress_cmd = app.add_subcommand(
      "stress", "adversarial safety sweep: random scenes, starts and commands pushing into the limitations");
  stress_cmd->add_option("--episodes", stress.episodes, "episodes (each run under every mode)");
  stress_cmd->add_option("--seed", stress.seed, "seed of the sweep");
  stress_cmd->add_option("--first-episode", stress.first_episode,
                         "index of the first episode run (to rerun the episodes a sweep names)");
  stress_cmd->add_option("--modes", stress.modes, "modes, comma separated (default: tr-tr,tt-rr,qp,vsd,stop)")
      ->delimiter(',');
  stress_cmd->add_option("--episode-s", stress.episode_s, "simulated time per episode [s]");
  stress_cmd->add_flag("--kinematic", stress.kinematic, "integrate joint velocities exactly (no dynamics)");
  stress_cmd->add_option("--threads", stress.threads, "worker threads (0: all cores)");
  stress_cmd->add_flag("--json", stress.json, "print the report as JSON (the file --merge reads)");
  stress_cmd->add_option("--shard", stress.shard,
                         "K/N: run only shard K of N of the episodes (merge the N reports with --merge)");
  stress_cmd->add_option("--robot", stress.robot,
                         "the arm to sweep: a robot name in assets/robots/ or a file (default: the UR5 and the "
                         "3-DOF Jaco in turn)");
  stress_cmd->add_option("--base", stress.base, "with --robot: the URDF link (MJCF body) the chain starts at");
  stress_cmd->add_option("--tip", stress.tip,
                         "with --robot: the URDF link (MJCF body) the chain ends at (links below it: fixed)");
  stress_cmd->add_option("--task-space", stress.task_space,
                         "with --robot: a URDF's or MJCF's task space, twist (>= 6 joints) or translation");
  stress_cmd->add_option("--merge", stress.merge,
                         "the --json reports of a sweep's shards: print the whole sweep's report")
      ->expected(1, -1);

  glissade::MergeOptions merge_options;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "study databases from several machines or sites into one new database");
  merge_cmd->add_option("db", merge_options.inputs, "study databases to merge")->required();
  merge_cmd->add_option("--out", merge_options.out, "the new database to write")->required();

  glissade::ExportOptions export_options;
  CLI::App* export_cmd = app.add_subcommand("export", "a study database as tidy CSV files");
  export_cmd->add_option("db", export_options.db, "study database")->required();
  export_cmd->add_option("--csv", export_options.csv_dir, "directory for the CSV files")->required();

  glissade::AnalyzeOptions analyze;
  CLI::App* analyze_cmd = app.add_subcommand(
      "analyze", "a study's tables, figures and tests from its database (report.md, stats.json, fig-*.svg)");
  analyze_cmd->add_option("db", analyze.db, "the study database (SQLite)")->required();
  analyze_cmd->add_option("--out", analyze.out, "directory for the report")->required();

  glissade::ReplayOptions replay_options;
  CLI::App* replay_cmd = app.add_subcommand(
      "replay", "play a recorded trial back headless and check it reproduces its record");
  replay_cmd->add_option("db", replay_options.db, "study database")->required();
  replay_cmd->add_option("--trial", replay_options.trial, "trial id (trials.csv: trial_id)")->required();
  replay_cmd->add_option("--out", replay_options.out, "directory for the replay's trace.csv");
  replay_cmd->add_flag("--gui", replay_options.gui, "play it in the desktop app, in real time");
  replay_cmd->add_option("--exit-after", replay_options.exit_after,
                         "--gui: quit after this much simulated time [s] (default: the trial's)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (app.get_subcommands().empty() || *gui_cmd) {
      gui.vsync = !gui_no_vsync;
      return glissade::runGui(gui);
    } else if (*inspect_cmd) {
      std::cout << glissade::inspect(inspect).dump(2) << "\n";
    } else if (*bench_cmd) {
      const nlohmann::json result = glissade::bench(bench);
      std::cout << (bench_json ? result.dump(2) + "\n" : glissade::benchTable(result));
    } else if (*scan_cmd) {
      scan.progress = !scan_quiet;
      const nlohmann::json report = glissade::scanToScene(scan);
      std::cout << glissade::scanReportText(report);
    } else if (*render_cmd) {
      render.panel = !render_no_panel;
      std::cout << glissade::renderFrame(render) << "\n";
    } else if (*study_cmd) {
      study.vsync = !study_no_vsync;
      study.synthetic_operator = study_operator->count() > 0;
      if (study.power) {
        std::cout << glissade::runStudyPowerCommand(study);
        return 0;
      }
      const nlohmann::json result = glissade::runStudy(study);
      std::cout << result.dump(2) << "\n";
      // a session whose record failed ends with the error shown, and this code
      if (!result.value("recording_error", std::string()).empty()) return 1;
    } else if (*stress_cmd) {
      return glissade::stress(stress);
    } else if (*merge_cmd) {
      std::cout << glissade::mergeStudies(merge_options).dump(2) << "\n";
    } else if (*export_cmd) {
      std::cout << glissade::exportStudy(export_options).dump(2) << "\n";
    } else if (*analyze_cmd) {
      std::cout << glissade::analyze(analyze).dump(2) << "\n";
    } else if (*replay_cmd && replay_options.gui) {
      return glissade::replayInGui(replay_options);
    } else if (*replay_cmd) {
      const nlohmann::json r = glissade::replay(replay_options);
      std::cout << r.dump(2) << "\n";
      if (!r["identical"].get<bool>()) return 1;  // the record is not reproduced
    } else if (*run_cmd) {
      if (run.compare) {
        std::cout << glissade::compareModes(run);
      } else {
        std::cout << glissade::runScene(run).dump(2) << "\n";
      }
    }
  } catch (const glissade::InputError& e) {
    std::cerr << "glissade: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // anything else that escapes is still reported, never an abort
    std::cerr << "glissade: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
