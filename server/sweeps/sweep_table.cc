#include "server/sweeps/sweep_table.h"

namespace slopesph::sweeps {
namespace {

using ordered = nlohmann::ordered_json;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A JSON value as a cell: a string as itself, null as empty, anything else as its JSON text.
template <typename Json>
std::string cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.template get<std::string>();
  return value.dump();
}

std::string warning_codes(const ordered& summary) {
  std::string codes;
  if (!summary.is_object() || !summary.contains("warnings")) return codes;
  for (const ordered& warning : summary["warnings"]) {
    if (!codes.empty()) codes += ";";
    codes += warning.value("code", std::string());
  }
  return codes;
}

void append_line(std::string& csv, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) csv += ",";
    csv += csv_field(fields[i]);
  }
  csv += "\r\n";
}

}  // namespace

bool any_summary_has(const std::vector<SweepRow>& rows, const std::string& name) {
  for (const SweepRow& row : rows)
    if (row.summary.is_object() && row.summary.contains(name)) return true;
  return false;
}

std::string sweep_csv(const SweepColumns& columns, const std::vector<SweepRow>& rows) {
  std::vector<std::string> header = {"member", "job_id", "status"};
  header.insert(header.end(), columns.varied.begin(), columns.varied.end());
  header.push_back("warnings");
  header.insert(header.end(), columns.summary.begin(), columns.summary.end());
  std::string csv;
  append_line(csv, header);
  for (const SweepRow& row : rows) {
    std::vector<std::string> fields = {std::to_string(row.member), row.job_id, row.status};
    for (const std::string& pointer : columns.varied) fields.push_back(cell(row.varied.value(pointer, nlohmann::json())));
    fields.push_back(warning_codes(row.summary));
    for (const std::string& name : columns.summary) {
      fields.push_back(row.summary.is_object() ? cell(row.summary.value(name, ordered())) : "");
    }
    append_line(csv, fields);
  }
  return csv;
}

ordered sweep_table_json(const SweepColumns& columns, const std::vector<SweepRow>& rows) {
  ordered table = ordered::object();
  table["columns"] = {{"varied", columns.varied}, {"summary", columns.summary}};
  ordered& members = table["members"] = ordered::array();
  for (const SweepRow& row : rows) {
    ordered entry = ordered::object();
    entry["member"] = row.member;
    entry["job_id"] = row.job_id.empty() ? ordered() : ordered(row.job_id);
    entry["status"] = row.status;
    entry["varied"] = ordered::object();
    for (const std::string& pointer : columns.varied) {
      entry["varied"][pointer] = ordered(row.varied.value(pointer, nlohmann::json()));
    }
    entry["warnings"] = row.summary.is_object() && row.summary.contains("warnings")
                            ? row.summary["warnings"]
                            : ordered::array();
    if (row.summary.is_object()) {
      ordered& numbers = entry["summary"] = ordered::object();
      for (const std::string& name : columns.summary) numbers[name] = row.summary.value(name, ordered());
    } else {
      entry["summary"] = nullptr;
    }
    members.push_back(std::move(entry));
  }
  return table;
}

}  // namespace slopesph::sweeps
