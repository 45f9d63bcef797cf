// The table of a sweep: one row per member, the varied values first, then every summary number,
// as CSV (for a spreadsheet or pandas) and as JSON. Shared by GET /sweeps/{id}/summary and
// `slopesph sweep`, which write the same columns in the same order.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slopesph::sweeps {

struct SweepRow {
  int member = 0;
  std::string job_id;  // "" from the command line
  std::string status;  // successful, failed, running, ...
  nlohmann::json varied;           // {pointer: value}
  nlohmann::ordered_json summary;  // the member's summary.json; null while it has none
};

// Whether any member's summary has the value `name` (a strength-reduction run's values, say).
bool any_summary_has(const std::vector<SweepRow>& rows, const std::string& name);

struct SweepColumns {
  std::vector<std::string> varied;   // the pointers, in the sweep's order
  std::vector<std::string> summary;  // summary.json's numbers, unit-suffixed (summary_fields.h)
};

// member, job_id, status, one column per varied pointer, warnings (codes joined by ";"), then
// one per summary number. RFC 4180: CRLF line ends, fields quoted when they need it. A member
// without a summary (not finished, failed) leaves its summary cells empty.
std::string sweep_csv(const SweepColumns& columns, const std::vector<SweepRow>& rows);

// {"columns": [...], "members": [{"member", "job_id", "status", "varied", "warnings",
// "summary": {name: value} or null}]}: the same table, typed.
nlohmann::ordered_json sweep_table_json(const SweepColumns& columns,
                                        const std::vector<SweepRow>& rows);

}  // namespace slopesph::sweeps
