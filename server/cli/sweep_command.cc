// slopesph sweep SWEEP.json --out DIR [--threads T] [--max-members N]: every member of a sweep
// (api/sweep.h, the document POST /sweeps takes) run in turn to DIR/member-NNN/, and the table of
// their summaries (server/sweeps/sweep_table.h, the columns GET /sweeps/{id}/summary has) as
// DIR/summary.csv and DIR/summary.json, rewritten after each member with DIR/summary.png (the
// crest displacement and factor of safety against the varied values, server/plots/sweep_plot.h). Run again on the same DIR,
// it keeps the members already done and continues an interrupted one from its checkpoint.
// Exit codes: 0 every member successful, 2 bad arguments or a bad sweep file (nothing run),
// 3 some member failed (the others ran), 75 interrupted (run again to continue), 1 I/O failure.
// With --slurm the members go to Slurm as job arrays instead (sweep_slurm.h) and
// `slopesph sweep --collect DIR` builds the table afterwards (75 while some have not ended).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/json_text.h"
#include "api/sweep.h"
#include "server/cli/interrupt_guard.h"
#include "server/cli/sweep_slurm.h"
#include "server/plots/sweep_plot.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/results/atomic_file.h"
#include "server/results/run_job.h"
#include "server/results/summary_fields.h"
#include "server/sweeps/sweep_table.h"
#include "server/usable_cores.h"
#include "solver/simulation.h"

namespace slopesph::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitIo = 1;
constexpr int kExitSomeFailed = 3;
constexpr int kExitResumable = 75;

struct SweepArguments {
  fs::path sweep;
  fs::path out;
  int threads = usable_cores();
  std::size_t max_members = 500;
  bool slurm = false;       // submit the members as Slurm job arrays
  std::string slurm_extra;  // further sbatch options
  fs::path collect;         // the folder of a --slurm sweep to tabulate
};

void say(const std::string& line) { std::fprintf(stderr, "slopesph sweep: %s\n", line.c_str()); }

// The sweep expanded and every member valid, or each problem printed and nullopt.
std::optional<api::ParsedSweep> load_sweep(const SweepArguments& args,
                                           std::vector<api::ParsedScenario>& parsed) {
  std::ifstream in(args.sweep, std::ios::binary);
  if (!in || fs::is_directory(args.sweep)) {
    say("cannot read " + args.sweep.string() + ": " + std::strerror(errno ? errno : EISDIR));
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  const api::ParsedText document = api::parse_json_text(text.str());
  if (!document.document) {
    say(args.sweep.string() + " is not JSON: " + document.error);
    return std::nullopt;
  }
  api::ParsedSweep sweep =
      api::parse_sweep(*document.document, {args.max_members}, api::vary_order_of(text.str()));
  if (document.document->is_object() && document.document->contains("subscriber")) {
    sweep.errors.push_back({"/subscriber", "callbacks are the service's (POST /sweeps); the "
                                           "command line sends none: remove it"});
  }
  for (const api::FieldError& e : sweep.errors) say(args.sweep.string() + ": " + e.pointer + ": " + e.message);
  if (!sweep.errors.empty()) return std::nullopt;
  const auto parse = [](const nlohmann::json& scenario) { return api::parse_scenario(scenario); };
  const std::vector<api::MemberError> errors = api::validate_members(sweep, parse, parsed);
  for (const api::MemberError& e : errors) {
    std::string members;
    for (const int m : e.members) members += (members.empty() ? "" : ", ") + std::to_string(m);
    say(args.sweep.string() + ": " + e.pointer + ": " + e.message + " (members " + members + ")");
  }
  if (!errors.empty()) return std::nullopt;
  return sweep;
}

fs::path member_dir(const fs::path& out, int index) {
  char name[32];
  std::snprintf(name, sizeof name, "member-%03d", index);
  return out / name;
}

// "/geometry/angle_deg=45, /ground_motion/amplitude_gal=300"
std::string varied_text(const nlohmann::json& varied) {
  std::string text;
  for (const auto& [pointer, value] : varied.items()) {
    text += (text.empty() ? "" : ", ") + pointer + "=" + value.dump();
  }
  return text;
}

nlohmann::ordered_json read_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json", std::ios::binary);
  if (!in) return nullptr;
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(in, nullptr, false);
  return summary.is_discarded() ? nlohmann::ordered_json() : summary;
}

// Runs one member to its folder; its status for the table. A member already done is kept.
std::string run_member(const api::ParsedScenario& parsed,
                       const api::SweepMember& member, const SweepArguments& args,
                       const CancelToken& cancel) {
  const fs::path dir = member_dir(args.out, member.index);
  if (fs::exists(dir / "summary.json")) return "successful";
  results::JobOptions options;
  options.threads = args.threads;
  options.sweep = results::SummarySweep{"", member.index, member.varied.dump()};
  try {
    results::run_job(*parsed.scenario, parsed.normalized.dump(), dir, options, cancel);
    return "successful";
  } catch (const NumericalInstability& failure) {
    say("member " + std::to_string(member.index) + " failed: " + failure.what());
  } catch (const ParticleLeftDomain& failure) {
    say("member " + std::to_string(member.index) + " failed: " + failure.what());
  }
  return "failed";
}

// A view of the table: one that cannot be drawn (no numeric varied value, PLplot missing) is
// said and left out; the sweep goes on.
void write_plot(const sweeps::SweepColumns& columns, const std::vector<sweeps::SweepRow>& rows,
                const fs::path& png) {
  const fs::path temporary = results::temporary_path(png);
  try {
    plots::draw_sweep_plot(columns, rows, plots::sweep_plot_values(columns, std::nullopt),
                           temporary);
    results::commit_file(temporary, png);
  } catch (const std::exception& error) {
    results::remove_quietly(temporary);
    results::remove_quietly(png);  // not the table of an earlier member
    say("warning: summary.png not drawn: " + std::string(error.what()));
  }
}

void write_table(const api::ParsedSweep& sweep, const std::vector<std::string>& statuses,
                 const fs::path& out) {
  sweeps::SweepColumns columns;
  for (const api::VariedField& field : sweep.varied) columns.varied.push_back(field.pointer);
  std::vector<sweeps::SweepRow> rows;
  for (const api::SweepMember& member : sweep.members) {
    const std::string& status = statuses[static_cast<std::size_t>(member.index)];
    rows.push_back({member.index, "", status, member.varied,
                    status == "successful" ? read_summary(member_dir(out, member.index))
                                           : nlohmann::ordered_json()});
  }
  columns.summary = results::summary_field_names(
      sweeps::any_summary_has(rows, results::kStrengthReductionFactorName));
  results::write_text_file_atomically(out / "summary.csv", sweeps::sweep_csv(columns, rows));
  results::write_text_file_atomically(out / "summary.json",
                                      sweeps::sweep_table_json(columns, rows).dump(2) + "\n");
  write_plot(columns, rows, out / "summary.png");
}

constexpr const char* kSweepCopy = "sweep.json";  // the sweep as submitted, for --collect

int submit_to_slurm(const SweepArguments& args, const api::ParsedSweep& sweep,
                    const std::vector<api::ParsedScenario>& parsed) {
  std::vector<std::string> statuses(sweep.members.size(), "accepted");
  std::vector<ArrayMember> pending;
  for (const api::SweepMember& member : sweep.members) {
    if (fs::exists(member_dir(args.out, member.index) / "summary.json")) {
      statuses[member.index] = "successful";  // done by an earlier submission
      continue;
    }
    pending.push_back({member.index, parsed[member.index].normalized.dump(), member.varied.dump()});
  }
  std::ifstream in(args.sweep, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  results::write_text_file_atomically(args.out / kSweepCopy, text.str());
  const SweepArrayOptions options{
      .threads = args.threads, .extra = args.slurm_extra, .max_array_size = {}};
  const std::vector<std::string> ids = submit_sweep_arrays(args.out, pending, options);
  write_table(sweep, statuses, args.out);
  std::string list;
  for (const std::string& id : ids) list += (list.empty() ? "" : " ") + id;
  std::printf("submitted %zu of %zu members as Slurm job array%s %s; `slopesph sweep --collect %s` "
              "tabulates them once they end\n",
              pending.size(), sweep.members.size(), ids.size() == 1 ? "" : "s", list.c_str(),
              args.out.c_str());
  return 0;
}

int collect(const SweepArguments& args, const api::ParsedSweep& sweep) {
  std::vector<std::string> statuses(sweep.members.size(), "accepted");
  std::size_t failed = 0, pending = 0;
  for (const api::SweepMember& member : sweep.members) {
    const auto code = member_exit_code(args.out, member.index);
    std::string& status = statuses[member.index];
    if (fs::exists(member_dir(args.out, member.index) / "summary.json")) {
      status = "successful";
    } else if (code) {
      status = "failed";
      ++failed;
      say("member " + std::to_string(member.index) + " failed (exit " + std::to_string(*code) +
          "); its log is in " + (args.out / "logs").string());
    } else {
      ++pending;
    }
  }
  write_table(sweep, statuses, args.out);
  std::printf("wrote %s and %s (%zu members, %zu failed, %zu not ended)\n",
              (args.out / "summary.csv").c_str(), (args.out / "summary.json").c_str(),
              sweep.members.size(), failed, pending);
  return pending > 0 ? kExitResumable : failed > 0 ? kExitSomeFailed : 0;
}

int run_sweep(SweepArguments args) {
  if (!args.collect.empty()) {
    args.out = args.collect;
    args.sweep = args.collect / kSweepCopy;
  }
  std::vector<api::ParsedScenario> parsed;
  const std::optional<api::ParsedSweep> sweep = load_sweep(args, parsed);
  if (!sweep) return kExitUsage;
  try {
    if (!args.collect.empty()) return collect(args, *sweep);
    fs::create_directories(args.out);
    if (args.slurm) return submit_to_slurm(args, *sweep, parsed);
    std::vector<std::string> statuses(sweep->members.size(), "accepted");
    CancelToken cancel;
    InterruptGuard interrupts(cancel);
    bool any_failed = false;
    for (const api::SweepMember& member : sweep->members) {
      say("member " + std::to_string(member.index + 1) + "/" + std::to_string(sweep->members.size()) +
          " (" + varied_text(member.varied) + ")");
      try {
        statuses[member.index] = run_member(parsed[member.index], member, args, cancel);
      } catch (const Cancelled&) {
        write_table(*sweep, statuses, args.out);
        say("interrupted; run the same command again to continue from member " +
            std::to_string(member.index));
        return kExitResumable;
      }
      any_failed = any_failed || statuses[member.index] == "failed";
      write_table(*sweep, statuses, args.out);
    }
    std::printf("wrote %s and %s (%zu members)\n", (args.out / "summary.csv").c_str(),
                (args.out / "summary.json").c_str(), sweep->members.size());
    return any_failed ? kExitSomeFailed : 0;
  } catch (const std::exception& error) {
    say(error.what());
    return kExitIo;
  }
}

}  // namespace

Command add_sweep_command(CLI::App& slopesph) {
  auto args = std::make_shared<SweepArguments>();
  CLI::App* sweep = slopesph.add_subcommand(
      "sweep", "run every member of a sweep to DIR/member-NNN/ and tabulate them in DIR/summary.csv");
  CLI::Option* file = sweep->add_option("SWEEP.json", args->sweep,
                                        "the sweep: {scenario, vary, combine, name, tags}")
                          ->type_name("");
  CLI::Option* out =
      sweep->add_option("--out", args->out, "the folder for the members and the table")
          ->type_name("DIR");
  sweep->add_flag("--slurm", args->slurm,
                  "submit the members as Slurm job arrays (split at the cluster's MaxArraySize) "
                  "instead of running them here");
  sweep->add_option("--slurm-extra", args->slurm_extra,
                    "further sbatch options for --slurm, e.g. '--partition=P --time=2:00:00'")
      ->type_name("'OPTIONS'");
  sweep->add_option("--collect", args->collect,
                    "tabulate the members of the --slurm sweep in DIR (exit 75 while some run)")
      ->type_name("DIR")
      ->excludes(file)
      ->excludes(out);
  // SWEEP.json and --out are required unless --collect names the sweep's folder.
  sweep->parse_complete_callback([args, file, out] {
    if (!args->collect.empty()) return;
    if (file->count() == 0) throw CLI::RequiredError(file->get_name());
    if (out->count() == 0) throw CLI::RequiredError(out->get_name());
  });
  sweep->add_option("--threads", args->threads, "solver threads of each member (default: the cores this process may use)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--max-members", args->max_members, "refuse a sweep of more members")
      ->check(CLI::Range(1, 100'000))
      ->capture_default_str();
  return {sweep, [args] { return run_sweep(*args); }};
}

}  // namespace slopesph::cli
