// slopesph run SCENARIO.json --out DIR [--threads T] [--checkpoint-interval-s S]: one scenario to
// DIR/result.h5, result.xdmf and summary.json, with DIR/checkpoint.h5 written every S s of wall
// time and on Ctrl-C or SIGTERM; slopesph run --resume DIR continues from that checkpoint (it
// holds the scenario). Exit codes: 0 done, 1 I/O failure or out of memory, 2 bad arguments, a
// bad scenario file or nothing to resume, 3 numerical instability or soil that left the model,
// 75 interrupted with a checkpoint to resume from, 130 interrupted without one. Every failure is
// one line on stderr, and so is each warning of a finished run.
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <new>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/json_text.h"
#include "api/scenario_json.h"
#include "server/command_line.h"
#include "server/cli/interrupt_guard.h"
#include "server/commands.h"
#include "server/results/atomic_file.h"
#include "server/results/checkpoint.h"
#include "server/results/progress_meter.h"
#include "server/results/run_job.h"
#include "server/usable_cores.h"
#include "solver/simulation.h"

namespace slopesph::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitIo = 1;
constexpr int kExitUnstable = 3;
constexpr int kExitResumable = 75;     // sysexits' EX_TEMPFAIL: try again (with --resume)
constexpr int kExitInterrupted = 130;  // the shell's code for SIGINT

// A failure the user must fix, as one line.
struct Failure {
  std::string message;
};

struct RunArguments {
  fs::path scenario;
  fs::path out;
  fs::path resume;  // the folder of the run to continue; then scenario and out are not given
  int threads = usable_cores();
  double checkpoint_interval_s = 300.0;
  // For a batch system (the service's Slurm executor): the progress as JSON, replaced at each
  // report, and the service's job id for summary.json.
  fs::path progress_file;
  std::string job_id;
  std::string sweep_member;  // {"sweep_id", "member", "varied"}: a service sweep's member
};

void fail_line(const std::string& message) {
  std::fprintf(stderr, "slopesph run: %s\n", message.c_str());
}

std::string read_file(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw Failure{"cannot read " + path.string() + ": a folder"};
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Failure{"cannot read " + path.string() + ": " + std::strerror(errno)};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Failure{"cannot read " + path.string()};
  return text.str();
}

api::ParsedScenario parse_scenario_text(const fs::path& path, const std::string& text) {
  api::ParsedText document = api::parse_json_text(text);
  if (!document.document) throw Failure{path.string() + " is not JSON: " + document.error};
  api::ParsedScenario parsed = api::parse_scenario(*document.document);
  if (parsed.errors.empty() && parsed.scenario) return parsed;
  const std::size_t problems = api::problem_count(parsed.errors);
  std::string message = path.string() + " is not a valid scenario (" + std::to_string(problems) +
                        (problems == 1 ? " error): " : " errors): ");
  for (std::size_t i = 0; i < parsed.errors.size(); ++i) {
    const api::FieldError& e = parsed.errors[i];
    message += (i > 0 ? "; " : "") + (e.pointer.empty() ? "/" : e.pointer) + ": " + e.message;
  }
  throw Failure{message};
}

api::ParsedScenario load_scenario(const fs::path& path) {
  return parse_scenario_text(path, read_file(path));
}

// Progress on stderr: a bar redrawn in place on a terminal, a line every few seconds otherwise.
class ProgressDisplay {
 public:
  ProgressDisplay() : terminal_(::isatty(STDERR_FILENO) == 1) {}
  ~ProgressDisplay() { end_bar(); }
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  double interval_s() const { return terminal_ ? 0.2 : kLineInterval; }

  // Returns the reading shown (or, for a log line not yet due, not shown).
  results::ProgressReading show(const Progress& progress) {
    const double now = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    const results::ProgressReading reading = meter_.update(progress, now);
    if (!terminal_ && progress.stage != Stage::done && now - last_line_ < kLineInterval) {
      return reading;  // reports come faster than this for a progress file
    }
    last_line_ = now;
    if (terminal_) {
      std::fprintf(stderr, "\r%s\x1b[K", results::format_progress_bar(reading, width()).c_str());
      bar_open_ = true;
      if (progress.stage == Stage::done) end_bar();
    } else {
      std::fprintf(stderr, "%s\n", results::format_progress_line(reading).c_str());
    }
    std::fflush(stderr);
    return reading;
  }

  // Leaves the bar's line so the next message starts on its own.
  void end_bar() {
    if (bar_open_) std::fputc('\n', stderr);
    bar_open_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr double kLineInterval = 5.0;  // s between log lines
  static int width() {
    winsize size{};
    const bool known = ::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0;
    return known ? size.ws_col - 1 : 79;  // not the last column: some terminals wrap there
  }

  results::ProgressMeter meter_;
  bool terminal_;
  bool bar_open_ = false;
  double last_line_ = -1e300;
};

// The reading as the service's job progress (JobProgress's fields), for --progress-file.
std::string progress_json(const results::ProgressReading& reading) {
  nlohmann::json progress{{"stage", stage_name(reading.stage)},
                          {"simulated_time_s", reading.time},
                          {"total_time_s", reading.total_time},
                          {"step", reading.step},
                          {"steps_per_second", reading.steps_per_second},
                          {"eta_s", nullptr}};
  if (reading.eta >= 0.0) progress["eta_s"] = reading.eta;
  return progress.dump() + "\n";
}

// Best effort, as progress is everywhere: a file that cannot be written does not stop the run.
void write_progress(const fs::path& file, const results::ProgressReading& reading) {
  try {
    results::write_text_file_atomically(file, progress_json(reading));
  } catch (const std::exception&) {
  }
}

// The headline numbers, read back from summary.json (the file the user will keep).
void print_finished(const results::JobFiles& files, int threads) {
  std::ifstream in(files.summary);
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  std::printf("wrote %s, %s, %s (%d solver thread%s)\n", files.hdf5.c_str(), files.xdmf.c_str(),
              files.summary.c_str(), threads, threads == 1 ? "" : "s");
  if (summary.is_object() && summary.contains("crest_displacement_m")) {
    std::printf("crest displacement %s m, max displacement %s m, failed particles %s\n",
                summary.at("crest_displacement_m").dump().c_str(),
                summary.value("max_displacement_m", nlohmann::json()).dump().c_str(),
                summary.value("failed_particles", nlohmann::json()).dump().c_str());
  }
}

// On stderr, after the headline numbers: a script that keeps stdout for itself still shows them
// to whoever ran it. A run with warnings has still succeeded (exit 0), as a service job does.
void print_warnings(const std::vector<Warning>& warnings) {
  for (const Warning& warning : warnings) {
    std::fprintf(stderr, "slopesph run: warning [%s]: %s\n", warning.code.c_str(),
                 warning.message.c_str());
  }
}

// "step 1200, t = 0.35 s (shaking)"
std::string checkpoint_point(const results::CheckpointEvent& event) {
  char text[96];
  std::snprintf(text, sizeof text, "step %ld, t = %.6g s (%s)", event.step, event.time,
                stage_name(event.stage));
  return text;
}

// What became of DIR's checkpoint, on stderr; the last one written is kept for the exit message.
struct CheckpointReport {
  const fs::path& out;
  ProgressDisplay& display;
  std::optional<results::CheckpointEvent> written;

  void operator()(const results::CheckpointEvent& event) {
    using Kind = results::CheckpointEvent::Kind;
    if (event.kind == Kind::written) {
      written = event;
      return;
    }
    display.end_bar();
    const std::string where = (out / results::kCheckpointName).string();
    if (event.kind == Kind::resumed) {
      std::fprintf(stderr, "slopesph run: resuming from %s at %s\n", where.c_str(),
                   checkpoint_point(event).c_str());
    } else {
      std::fprintf(stderr, "slopesph run: warning: not resuming from %s: %s; starting over\n",
                   where.c_str(), event.detail.c_str());
    }
  }
};

// --sweep-member, as the service writes it into a batch script.
results::SummarySweep sweep_member(const std::string& text) {
  const nlohmann::json member = nlohmann::json::parse(text, nullptr, false);
  if (!member.is_object() || !member.value("sweep_id", nlohmann::json()).is_string() ||
      !member.value("member", nlohmann::json()).is_number_integer()) {
    throw Failure{"--sweep-member needs {\"sweep_id\": ..., \"member\": N, \"varied\": {...}}"};
  }
  return {member["sweep_id"].get<std::string>(), member["member"].get<int>(),
          member.value("varied", nlohmann::json::object()).dump()};
}

int run_scenario(const RunArguments& args, const api::ParsedScenario& parsed,
                 const std::string& scenario_json) {
  ProgressDisplay display;
  CancelToken cancel;
  InterruptGuard interrupts(cancel);
  CheckpointReport checkpoints{args.out, display, std::nullopt};
  results::JobOptions options;
  options.threads = args.threads;
  options.progress_interval_s =
      args.progress_file.empty() ? display.interval_s() : std::min(display.interval_s(), 1.0);
  options.on_progress = [&display, &args](const Progress& progress) {
    const results::ProgressReading reading = display.show(progress);
    if (!args.progress_file.empty()) write_progress(args.progress_file, reading);
  };
  options.job_id = args.job_id;
  if (!args.sweep_member.empty()) options.sweep = sweep_member(args.sweep_member);
  options.checkpoint_interval_s = args.checkpoint_interval_s;
  options.checkpoint_on_stop = [] { return true; };
  options.resume = !args.resume.empty();
  options.on_checkpoint = [&checkpoints](const results::CheckpointEvent& e) { checkpoints(e); };
  try {
    const results::JobResult result =
        results::run_job(*parsed.scenario, scenario_json, args.out, options, cancel);
    display.end_bar();
    print_finished(result.files, args.threads);
    print_warnings(result.summary.warnings);
    return 0;
  } catch (const NumericalInstability& error) {
    display.end_bar();
    fail_line(std::string("the simulation became numerically unstable (") + error.what() +
              "); no result files were written. A smaller time_integration.cfl or more "
              "artificial viscosity may help");
    return kExitUnstable;
  } catch (const ParticleLeftDomain& error) {
    display.end_bar();
    fail_line(std::string("soil left the model (") + error.what() +
              "); no result files were written. The rigid base or a side wall did not hold it: "
              "more discretization.boundary_layers or a smaller time_integration.cfl may help");
    return kExitUnstable;
  } catch (const Cancelled&) {
    display.end_bar();
    if (!checkpoints.written) {
      fail_line("interrupted; no result files were written");
      return kExitInterrupted;
    }
    fail_line("interrupted at " + checkpoint_point(*checkpoints.written) + "; checkpoint in " +
              (args.out / results::kCheckpointName).string() + ": `slopesph run --resume " +
              args.out.string() + "` continues the run");
    return kExitResumable;
  } catch (const std::bad_alloc&) {
    display.end_bar();
    fail_line(
        "out of memory; no result files were written. A larger particle_spacing_m needs less");
    return kExitIo;
  } catch (const std::exception& error) {
    display.end_bar();
    fail_line(std::string("cannot write the results in ") + args.out.string() + ": " +
              error.what());
    return kExitIo;
  }
}

// --resume DIR: the scenario is the checkpoint's, verbatim, so run_job finds it the same.
int resume_run(RunArguments args) {
  args.out = args.resume;
  const fs::path path = args.resume / results::kCheckpointName;
  std::error_code error;
  if (!fs::exists(path, error))
    throw Failure{"nothing to resume in " + args.resume.string() + ": no " + path.string()};
  results::CheckpointHeader header;
  try {
    header = results::read_checkpoint_header(path);
  } catch (const std::exception& e) {
    throw Failure{"cannot resume from " + path.string() + ": " + e.what()};
  }
  // Only the code's side can differ here: the scenario is the checkpoint's own.
  const std::string mismatch = results::checkpoint_mismatch(header, header.scenario_json);
  if (!mismatch.empty()) {
    throw Failure{"cannot resume from " + path.string() + ": " + mismatch +
                  "; `slopesph run SCENARIO.json --out " + args.resume.string() +
                  "` starts the run over"};
  }
  return run_scenario(args, parse_scenario_text(path, header.scenario_json), header.scenario_json);
}

int run_parsed(const RunArguments& args) {
  try {
    if (!args.resume.empty()) return resume_run(args);
    const api::ParsedScenario parsed = load_scenario(args.scenario);
    return run_scenario(args, parsed, parsed.normalized.dump());
  } catch (const Failure& failure) {
    fail_line(failure.message);
    return kExitUsage;
  }
}

}  // namespace

Command add_run_command(CLI::App& slopesph) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* run = slopesph.add_subcommand(
      "run", "run one scenario to DIR/result.h5, DIR/result.xdmf and DIR/summary.json");
  // Not CLI::ExistingFile: load_scenario says why a file cannot be read (errno), in one line.
  // Required unless --resume: run_parsed says so.
  CLI::Option* scenario =
      run->add_option("SCENARIO.json", args->scenario, "the scenario")->type_name("");
  CLI::Option* out =
      run->add_option("--out", args->out, "the folder for the result files")->type_name("DIR");
  run->add_option("--resume", args->resume,
                  "continue the interrupted run in DIR from DIR/checkpoint.h5 (its scenario)")
      ->type_name("DIR")
      ->excludes(scenario)
      ->excludes(out);
  run->add_option("--checkpoint-interval-s", args->checkpoint_interval_s,
                  "wall time between checkpoints (DIR/checkpoint.h5); 0: only on Ctrl-C or "
                  "SIGTERM")
      ->check(kNonNegative)
      ->capture_default_str();
  // SCENARIO.json and --out are required unless --resume names the run (CLI11 has no "required
  // unless"): the same message and hint as a required option's.
  run->parse_complete_callback([args, scenario, out] {
    if (!args->resume.empty()) return;
    if (scenario->count() == 0) throw CLI::RequiredError(scenario->get_name());
    if (out->count() == 0) throw CLI::RequiredError(out->get_name());
  });
  run->add_option("--progress-file", args->progress_file,
                  "replace FILE with the progress as JSON at each report, for a batch system")
      ->type_name("FILE");
  run->add_option("--job-id", args->job_id, "the service's job id, echoed in summary.json")
      ->type_name("ID");
  run->add_option("--sweep-member", args->sweep_member,
                  "the service sweep's member this run is, echoed in summary.json")
      ->type_name("JSON");
  run->add_option("--threads", args->threads,
                  "solver threads (default: the cores this process may use, its CPU affinity)")
      ->check(CLI::Range(1, 1024));
  return {run, [args] { return run_parsed(*args); }};
}

}  // namespace slopesph::cli
