// Sweeps: one request that queues a grid of jobs (api/sweep.h), its status with the members'
// varied values, the table of their summaries (JSON or CSV) and its plot (PNG), and its dismissal.
#include "api/sweep.h"  // before httplib.h: it brings in Eigen
#include "server/plots/sweep_plot.h"
#include "server/service/http_routes.h"
#include "server/service/problem.h"
#include "server/service/service_context.h"
#include "server/service/submission.h"
#include "server/service/subscriber.h"
#include "server/service/sweep_document.h"
#include "server/sweeps/sweep_table.h"

#include <httplib.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace slopesph::service {
namespace {

[[noreturn]] void throw_invalid_sweep(const nlohmann::json& errors, std::size_t count) {
  throw ProblemError({422,
                      problem_type("invalid-sweep"),
                      "Invalid sweep",
                      std::to_string(count) + " problem(s) in the sweep; see errors",
                      {{"errors", errors}}});
}

// The sweep read, expanded and every member validated, or a 422 problem listing every error.
api::ParsedSweep checked_sweep(ServiceContext& context, const nlohmann::json& document,
                               const std::string& body, std::vector<api::ParsedScenario>& parsed,
                               ParsedSubscriber& subscriber) {
  api::ParsedSweep sweep =
      api::parse_sweep(document, {context.config.max_sweep_members}, api::vary_order_of(body));
  if (document.is_object() && document.contains("subscriber")) {
    subscriber = parse_subscriber(document.at("subscriber"));
    sweep.errors.insert(sweep.errors.end(), subscriber.errors.begin(), subscriber.errors.end());
  }
  if (sweep.errors.empty() && sweep.members.size() > static_cast<std::size_t>(context.config.max_queued)) {
    sweep.errors.push_back({"/vary", "the sweep has " + std::to_string(sweep.members.size()) +
                                         " members; this server queues at most " +
                                         std::to_string(context.config.max_queued) + " jobs"});
  }
  if (!sweep.errors.empty()) {
    throw_invalid_sweep(api::errors_to_json(sweep.errors), api::problem_count(sweep.errors));
  }
  const auto parse = [&](const nlohmann::json& scenario) {
    return context.contract.parse(scenario, context.config.limits);
  };
  const std::vector<api::MemberError> errors = api::validate_members(sweep, parse, parsed);
  if (!errors.empty()) throw_invalid_sweep(api::member_errors_to_json(errors), errors.size());
  return sweep;
}

// `body`: the request as sent; a replay must match it in its order of keys too, which orders the
// members.
NewSweep new_sweep(const ServiceContext& context, const httplib::Request& request,
                   const api::ParsedSweep& sweep, const std::string& body) {
  nlohmann::json varied = nlohmann::json::array();
  for (const api::VariedField& field : sweep.varied) {
    varied.push_back({{"pointer", field.pointer}, {"values", field.values}});
  }
  return {new_id(),    request_owner(context, request).value_or(""),
          sweep.name,  sweep.tags,
          sweep.combine, std::move(varied),
          nlohmann::ordered_json::parse(body).dump()};
}

[[noreturn]] void throw_no_room(const ServiceContext& context, std::int64_t waiting,
                                std::size_t members) {
  throw ProblemError(
      {429,
       problem_type("queue-full"),
       "Queue full",
       std::to_string(waiting) + " of at most " + std::to_string(context.config.max_queued) +
           " jobs are waiting: no room for this sweep's " + std::to_string(members) +
           " members; retry later",
       nlohmann::json::object(),
       {{"Retry-After", std::to_string(context.config.retry_after_s)}}});
}

void submit_sweep(ServiceContext& context, const httplib::Request& request,
                  httplib::Response& response, const std::string& body) {
  const nlohmann::json document = parse_body(body);
  const std::optional<std::string> key = idempotency_key(request);
  std::vector<api::ParsedScenario> parsed;
  ParsedSubscriber subscriber;
  const api::ParsedSweep sweep = checked_sweep(context, document, body, parsed, subscriber);
  if (subscriber.subscriber) subscriber.subscriber->link_base = link_base(request);
  const NewSweep record = new_sweep(context, request, sweep, body);
  std::vector<NewJob> members;
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    NewJob job = new_job(context, request, parsed[i]);
    job.sweep = SweepMembership{record.id, sweep.members[i].index, sweep.members[i].varied};
    job.subscriber = subscriber.subscriber;  // every member's events, each signed alike
    members.push_back(std::move(job));
  }
  const SweepSubmission submission =
      context.store.insert_sweep(record, members, key, context.config.max_queued);
  if (submission.outcome == Submission::Outcome::queue_full) {
    throw_no_room(context, submission.queued, members.size());
  }
  if (submission.outcome == Submission::Outcome::key_reused) {
    throw ProblemError({422, problem_type("idempotency-key-reused"), "Idempotency-Key reused",
                        "this Idempotency-Key was used in the last 24 h for sweep " +
                            submission.sweep->id + " with another request"});
  }
  if (submission.outcome == Submission::Outcome::created) {
    for (const NewJob& job : members) {
      context.log.job(job.id, "accepted",
                      {{"total_simulated_s", job.total_time_s},
                       {"sweep", record.id},
                       {"member", job.sweep->index}});
      context.pool.notify_submitted();
    }
  }
  const SweepRecord& stored = *submission.sweep;
  response.set_header("Location", "/sweeps/" + stored.id);
  const int status = submission.outcome == Submission::Outcome::replayed ? 200 : 201;
  send_json(response, status,
            sweep_document(stored, context.store.sweep_members(stored.id), link_base(request)));
}

SweepRecord visible_sweep(ServiceContext& context, const httplib::Request& request,
                          const std::string& id) {
  std::optional<SweepRecord> sweep = context.store.find_sweep(id, request_owner(context, request));
  if (!sweep) {
    throw ProblemError({404, problem_type("no-such-sweep"), "No such sweep", "there is no sweep " + id});
  }
  return std::move(*sweep);
}

// The member's summary.json as written, or null (not finished, or its file unreadable).
nlohmann::ordered_json member_summary(const ServiceContext& context, const JobRecord& job) {
  if (job.status != JobStatus::successful) return nullptr;
  std::ifstream file(context.results.file(job.id, "summary.json"), std::ios::binary);
  if (!file) return nullptr;
  nlohmann::ordered_json summary = nlohmann::ordered_json::parse(file, nullptr, false);
  return summary.is_discarded() ? nlohmann::ordered_json() : summary;
}

// The sweep's table: its columns and a row per member.
struct SweepTable {
  sweeps::SweepColumns columns;
  std::vector<sweeps::SweepRow> rows;
};

SweepTable sweep_table(ServiceContext& context, const SweepRecord& sweep) {
  SweepTable table;
  for (const nlohmann::json& field : sweep.varied)
    table.columns.varied.push_back(field.value("pointer", ""));
  for (const JobRecord& job : context.store.sweep_members(sweep.id)) {
    table.rows.push_back({job.sweep ? job.sweep->index : 0, job.id, status_name(job.status),
                          job.sweep ? job.sweep->varied : nlohmann::json::object(),
                          member_summary(context, job)});
  }
  if (context.contract.summary_columns)
    table.columns.summary = context.contract.summary_columns(table.rows);
  return table;
}

void send_summary(ServiceContext& context, const httplib::Request& request,
                  httplib::Response& response, const std::string& id, bool csv) {
  const SweepTable t = sweep_table(context, visible_sweep(context, request, id));
  if (csv) {
    response.status = 200;
    response.set_header("Content-Disposition",
                        "inline; filename=\"sweep-" + id + "-summary.csv\"");
    response.set_content(sweeps::sweep_csv(t.columns, t.rows), "text/csv; charset=utf-8");
    return;
  }
  nlohmann::ordered_json table = sweeps::sweep_table_json(t.columns, t.rows);
  table["sweepID"] = id;
  response.status = 200;
  response.set_content(table.dump(2) + "\n", "application/json");
}

// PLplot writes files: the plot goes through a private temporary file and is sent as bytes.
std::string drawn_sweep_plot(const SweepTable& t, const std::vector<std::string>& values) {
  std::string name = (std::filesystem::temp_directory_path() / "slopesph-sweep-XXXXXX").string();
  const int descriptor = ::mkstemp(name.data());
  if (descriptor < 0) throw std::runtime_error("cannot create a temporary file for summary.png");
  ::close(descriptor);
  try {
    plots::draw_sweep_plot(t.columns, t.rows, values, name);
  } catch (...) {
    std::filesystem::remove(name);
    throw;
  }
  std::ifstream file(name, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  std::filesystem::remove(name);
  return bytes.str();
}

// ?value=NAME: one summary number; without it the crest displacement and the factor of safety.
void send_summary_plot(ServiceContext& context, const httplib::Request& request,
                       httplib::Response& response, const std::string& id) {
  const SweepTable t = sweep_table(context, visible_sweep(context, request, id));
  std::optional<std::string> value;
  if (request.has_param("value")) value = request.get_param_value("value");
  std::vector<std::string> values;
  try {
    values = plots::sweep_plot_values(t.columns, value);
  } catch (const plots::SweepPlotRefused& refused) {
    throw ProblemError({400, problem_type("invalid-parameter"), "Invalid query parameter",
                        std::string("value: ") + refused.what()});
  }
  std::string png;
  try {
    png = drawn_sweep_plot(t, values);
  } catch (const plots::SweepPlotRefused& refused) {
    throw ProblemError({404, problem_type("no-such-file"), "No summary plot", refused.what()});
  }
  response.status = 200;
  response.set_content(png, "image/png");
}

// Whether the client asked for CSV: Accept names text/csv with a quality above 0.
bool wants_csv(const httplib::Request& request) {
  const std::string accept = request.get_header_value("Accept");
  const std::size_t at = accept.find("text/csv");
  if (at == std::string::npos) return false;
  const std::string range = accept.substr(at, accept.find(',', at) - at);
  const std::size_t q = range.find("q=");
  if (q == std::string::npos) return true;
  return std::strtod(range.c_str() + q + 2, nullptr) > 0.0;
}

void dismiss_sweep(ServiceContext& context, const httplib::Request& request,
                   httplib::Response& response, const std::string& id) {
  const SweepRecord sweep = visible_sweep(context, request, id);
  for (const JobRecord& job : context.store.sweep_members(id)) {
    if (job.status == JobStatus::dismissed) continue;  // DELETE is idempotent; its log lines too
    context.log.job(job.id, "dismiss requested",
                    {{"status_before", status_name(job.status)}, {"sweep", id}});
    context.pool.dismiss(job.id);
  }
  send_json(response, 200,
            sweep_document(sweep, context.store.sweep_members(id), link_base(request)));
}

}  // namespace

std::vector<Route> sweep_routes(ServiceContext& context) {
  ServiceContext* c = &context;
  std::vector<Route> routes;
  routes.push_back(
      {"POST", "/sweeps", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         submit_sweep(*c, request, response, input.body);
       }});
  routes.push_back({"GET", "/sweeps", true,
                    [c](const httplib::Request& request, httplib::Response& response,
                        const RouteInput&) {
                      send_json(response, 200,
                                sweep_list_document(
                                    c->store.list_sweeps(request_owner(*c, request), 1000),
                                    link_base(request)));
                    }});
  routes.push_back(
      {"GET", "/sweeps/{sweepID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         const SweepRecord sweep = visible_sweep(*c, request, input.path[0]);
         send_json(response, 200,
                   sweep_document(sweep, c->store.sweep_members(sweep.id), link_base(request)));
       }});
  routes.push_back(
      {"DELETE", "/sweeps/{sweepID}", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         dismiss_sweep(*c, request, response, input.path[0]);
       }});
  routes.push_back(
      {"GET", "/sweeps/{sweepID}/summary", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         send_summary(*c, request, response, input.path[0], wants_csv(request));
       }});
  routes.push_back(
      {"GET", "/sweeps/{sweepID}/summary.png", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         send_summary_plot(*c, request, response, input.path[0]);
       }});
  routes.push_back(
      {"GET", "/sweeps/{sweepID}/summary.csv", true,
       [c](const httplib::Request& request, httplib::Response& response, const RouteInput& input) {
         send_summary(*c, request, response, input.path[0], true);
       }});
  return routes;
}

}  // namespace slopesph::service
