// The words and figures of report.pdf's first page, from the run's normalized scenario and its
// summary.json document: no drawing here, so the text can be read (and tested) on its own.
// Numbers of the summary are written as summary.json writes them (the same digits), so a reader
// can find each figure of the report in the file.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slopesph::plots {

// One line of a table: what it is, and its value with unit ("" when unknown).
struct ReportRow {
  std::string label;
  std::string value;
};

struct ReportText {
  std::string title;                  // "SlopeSPH screening report: NAME"
  std::vector<ReportRow> scenario;    // geometry, soil, groundwater, motion (or the strength-
                                      // reduction search), damping, particles, gravity loading
  std::vector<ReportRow> answers;     // limit equilibrium, k_y, Newmark beside SPH
  std::vector<ReportRow> run;         // steps, simulated time, energy balance, versions, times
  std::vector<std::string> warnings;  // "[code] message"; empty: none
};

struct ReportProvenance {
  std::string code_version;           // of the code that ran (summary.json's code_version)
  std::string created_utc;            // when the run started (/metadata@created_utc), "" unknown
  std::optional<double> wall_time_s;  // the run's wall time, when the run draws its own report
  std::string plotting;               // the plotting library and its version
};

// Missing keys read as "?" rather than fail: a report of an older result still says what it can.
ReportText report_text(const nlohmann::json& scenario, const nlohmann::json& summary,
                       const ReportProvenance& provenance);

}  // namespace slopesph::plots
