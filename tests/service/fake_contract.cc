#include "tests/service/fake_contract.h"

#include <chrono>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "server/service/result_files.h"
#include "solver/simulation.h"

namespace slopesph::service::testing {
namespace {

const nlohmann::json& fake_schema() {
  static const nlohmann::json schema = {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"type", "object"},
      {"required", {"steps"}},
      {"properties",
       {{"steps", {{"type", "integer"}, {"description", "steps to take"}}},
        {"step_ms", {{"type", "integer"}, {"description", "wall milliseconds per step"}}}}}};
  return schema;
}

api::ParsedScenario fake_parse(const nlohmann::json& document, const api::Limits&) {
  api::ParsedScenario parsed;
  if (!document.is_object()) {
    parsed.errors.push_back({"", "must be an object"});
    return parsed;
  }
  if (!document.contains("steps") || !document.at("steps").is_number_integer()) {
    parsed.errors.push_back({"/steps", "required: an integer"});
  }
  if (document.contains("invalid")) {
    for (const auto& pointer : document.at("invalid")) {
      parsed.errors.push_back({pointer.get<std::string>(), "is invalid"});
    }
  }
  if (!parsed.errors.empty()) return parsed;
  parsed.scenario = Scenario{};
  parsed.scenario->name = document.value("name", "fake");
  parsed.normalized = document;
  parsed.normalized["step_ms"] = document.value("step_ms", 10);
  if (document.contains("tags")) {
    parsed.tags = document.at("tags").get<std::map<std::string, std::string>>();
  }
  parsed.estimate.gravity_steps = document.at("steps").get<long>();
  return parsed;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

ScenarioContract::AnalysisAnswer fake_analysis(const Scenario& scenario, long) {
  const std::string prefix = "analysis-ms-";
  if (scenario.name.rfind(prefix, 0) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(std::stol(scenario.name.substr(prefix.size()))));
  return {nlohmann::json{{"fake", true}, {"name", scenario.name}}, {}};
}

}  // namespace

ScenarioContract fake_contract() {
  return {.parse = fake_parse,
          .estimate_json =
              [](const Estimate& estimate) {
                return nlohmann::json{{"steps", estimate.gravity_steps}};
              },
          .schema = fake_schema,
          // The fake runner's summary.json is its scenario: these are its numbers.
          .summary_columns =
              [](const std::vector<sweeps::SweepRow>&) {
                return std::vector<std::string>{"steps", "step_ms"};
              },
          // A stand-in analysis that takes the milliseconds its scenario's name gives
          // ("analysis-ms-3000"), for the concurrency limit of POST /analyses/limit-equilibrium.
          .limit_equilibrium = fake_analysis};
}

JobRunner fake_runner(FakeRunLog& log) {
  return [&log](const RunRequest& request, const ProgressSink& on_progress,
                const CancelToken& cancel) {
    ++log.runs_started;
    const auto document = nlohmann::json::parse(request.scenario_json);
    const long steps = document.at("steps").get<long>();
    const auto step_time = std::chrono::milliseconds(document.at("step_ms").get<int>());
    const double total_time = 25.0;  // s: the default scenario's gravity + shaking
    for (long step = 1; step <= steps; ++step) {
      if (cancel.cancelled()) throw Cancelled();
      ++log.steps_begun;
      std::this_thread::sleep_for(step_time);
      ++log.steps;
      Progress progress;
      progress.stage = step * 2 <= steps ? Stage::gravity : Stage::shaking;
      progress.total_time = total_time;
      progress.time = total_time * static_cast<double>(step) / static_cast<double>(steps);
      progress.step = step;
      on_progress(progress);
    }
    if (document.contains("fail")) {
      throw JobFailure(parse_reason(document.at("fail")).value_or(FailureReason::internal),
                       "the fake run failed on request");
    }
    // Every published file (result_files.h), summary.json the scenario, the others filler;
    // those named in "not_drawn" left out and told, as a picture that run_job could not draw.
    std::set<std::string> not_drawn;
    if (document.contains("not_drawn")) {
      for (const auto& name : document.at("not_drawn")) not_drawn.insert(name.get<std::string>());
    }
    for (const ResultFile& file : kResultFiles) {
      const std::string name = file.name;
      if (not_drawn.count(name) != 0) {
        if (request.on_picture_failure) request.on_picture_failure(name + " not drawn: on request");
        continue;
      }
      write_file(request.out_dir / name,
                 name == "summary.json" ? request.scenario_json : std::string(1000, 'h'));
    }
    if (!document.contains("warnings")) return std::vector<Warning>{};
    return warnings_from_json(document.at("warnings"));
  };
}

}  // namespace slopesph::service::testing
