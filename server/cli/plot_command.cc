// slopesph plot RESULT.h5 [--frame T] [--field plastic_strain|displacement] --out X.png: draws a
// frame's particles again from an existing result.h5, the same picture run_job writes as
// final.png (or displacement.png), for any frame. Exit 0 drawn; 2 bad arguments, a missing or
// unreadable RESULT.h5, or a time outside the run's frames (one line on stderr); 1 the picture
// could not be written.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "server/command_line.h"
#include "server/commands.h"
#include "server/plots/run_pictures.h"
#include "server/results/atomic_file.h"

namespace slopesph::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitIo = 1;

struct PlotArguments {
  fs::path result;
  std::optional<double> frame_time_s;  // unset: the last frame
  std::string field = "plastic_strain";
  fs::path out;
};

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "slopesph plot: %s\n", message.c_str());
  return code;
}

int plot_parsed(const PlotArguments& args) {
  const std::optional<plots::ParticleField> field = plots::particle_field_named(args.field);
  if (!field) {
    return fail(kExitUsage, "unknown --field '" + args.field +
                                "'; the fields are plastic_strain and displacement");
  }
  if (!fs::is_regular_file(args.result)) return fail(kExitUsage, args.result.string() + ": no such file");
  plots::RunOverview run;
  std::size_t frame = 0;
  try {
    run = plots::read_overview(args.result);
    frame = args.frame_time_s ? plots::frame_nearest(run.frame_times_s, *args.frame_time_s)
                              : plots::frame_nearest(run.frame_times_s, run.frame_times_s.back());
  } catch (const std::out_of_range& outside) {
    return fail(kExitUsage, "--frame: " + std::string(outside.what()));
  } catch (const std::exception& error) {
    return fail(kExitUsage, args.result.string() + " is not a readable result.h5: " + error.what());
  }
  const fs::path temporary = results::temporary_path(args.out);
  try {
    const plots::ParticleFrame particles = plots::read_frame(args.result, frame);
    plots::draw_particle_picture(run, particles, *field, temporary);
    results::commit_file(temporary, args.out);
    std::printf("%s: frame %zu, t = %g s\n", args.out.c_str(), frame, particles.time_s);
  } catch (const std::exception& error) {
    results::remove_quietly(temporary);
    return fail(kExitIo, "cannot draw " + args.out.string() + ": " + error.what());
  }
  return 0;
}

}  // namespace

Command add_plot_command(CLI::App& slopesph) {
  auto args = std::make_shared<PlotArguments>();
  CLI::App* plot = slopesph.add_subcommand(
      "plot", "draw a frame's particles from RESULT.h5 to a PNG (as final.png of a run)");
  // Not CLI::ExistingFile: plot_parsed says which file is missing, in the command's own words.
  plot->add_option("RESULT.h5", args->result, "a result.h5 written by slopesph run or the service")
      ->type_name("")
      ->required();
  plot->add_option("--frame", args->frame_time_s,
                   "time since the start of shaking, s: the frame nearest it (default: the last)")
      ->type_name("T");
  plot->add_option("--field", args->field, "colour by plastic_strain or displacement")
      ->type_name("FIELD")
      ->capture_default_str();
  plot->add_option("--out", args->out, "the PNG to write")->type_name("X.png")->required();
  return {plot, [args] { return plot_parsed(*args); }};
}

}  // namespace slopesph::cli
