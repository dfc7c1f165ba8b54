// POST /v1/jobs (a RenderJob; Idempotency-Key), GET /v1/jobs (?state, ?name, ?label=key=value (repeatable),
// ?pageSize, ?pageToken; ?limit, pageSize's former name), GET /v1/jobs/{id}, DELETE /v1/jobs/{id} (204 for a
// finished job, which is removed with its files; a queued or running job is cancelled instead, as before
// POST :cancel existed: deprecated, for one release), POST /v1/jobs/{id}:cancel (200 with the job CANCELLED when
// it was queued, CANCELLING when it was running, unchanged when it was cancelling; 409 once finished) and
// POST /v1/jobs/{id}:requeue (a failed or cancelled job queued again; 409 otherwise).
#include <algorithm>
#include <cctype>

#include "server/core/job_validation.h"
#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/proto_json.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

/// ?state= takes the enum's name (JOB_STATE_RUNNING) or its short lower-case form (running).
v1::JobState parse_state(const std::string& text) {
  v1::JobState state = v1::JOB_STATE_UNSPECIFIED;
  if (v1::JobState_Parse(text, &state)) return state;
  std::string upper = "JOB_STATE_";
  for (const char c : text) upper += char(std::toupper(static_cast<unsigned char>(c)));
  const bool lower_case = std::all_of(text.begin(), text.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); });
  if (lower_case && !text.empty() && text != "unspecified" && v1::JobState_Parse(upper, &state)) return state;
  throw ApiError(ErrorCode::invalid_argument,
                 "state: " + quote_request_text(text) +
                     " is not a job state (queued, running, cancelling, succeeded, failed, cancelled or JOB_STATE_...)",
                 "state");
}

/// Each ?label=key=value into `labels`, checked as a job's labels are (the error names the parameter "label").
/// Returns false when one key is given with two values: all filters must match and a job has one value a key,
/// so nothing can (as a Kubernetes selector "a=1,a=2" selects nothing).
bool add_label_filters(const httplib::Request& request, v1::ListJobsRequest& list) {
  bool can_match = true;
  auto& labels = *list.mutable_labels();
  for (const std::string& text : query_values(request, "label")) {
    const size_t equals = text.find('=');
    if (equals == std::string::npos) {
      throw ApiError(ErrorCode::invalid_argument,
                     "label: " + quote_request_text(text) + " is not key=value (one label a parameter)", "label");
    }
    const std::string key = text.substr(0, equals);
    const std::string value = text.substr(equals + 1);
    const auto [place, inserted] = labels.insert({key, value});
    if (!inserted && place->second != value) {
      google::protobuf::Map<std::string, std::string> other;
      other[key] = value;
      check_labels(other, "label");
      can_match = false;
    }
  }
  check_labels(labels, "label");
  return can_match;
}

void set_job_response(httplib::Response& response, const v1::Job& job) {
  response.set_content(to_json(job), "application/json");
}

}  // namespace

void handle_submit_job(HttpContext& context, const httplib::Request& request, httplib::Response& response,
                       const httplib::ContentReader& reader) {
  check_query_parameters(request, {});
  require_json_content(request);
  const std::string body = read_body(reader, context.backend.config().limits.max_body_bytes);
  if (body.empty()) throw ApiError(ErrorCode::invalid_argument, "the body is empty: expected a RenderJob object");
  v1::RenderJob spec;
  parse_json_message(body, &spec);
  if (request.get_header_value_count("Idempotency-Key") > 1) {
    throw ApiError(ErrorCode::invalid_argument, "Idempotency-Key: given more than once", "Idempotency-Key");
  }
  // cpp-httplib drops a header field with an empty value, so an empty key is no key (openapi.yaml says so).
  const std::string key = request.get_header_value("Idempotency-Key");
  const SubmitResult result = context.backend.submit_job(std::move(spec), key);
  response.status = result.created ? 202 : 200;
  response.set_header("Location", "/v1/jobs/" + result.job.id());
  set_job_response(response, result.job);
}

void handle_list_jobs(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {"state", "limit", "pageSize", "pageToken", "name", "label"}, {"label"});
  v1::ListJobsRequest list;
  if (request.has_param("state")) list.set_state(parse_state(request.get_param_value("state")));
  // Both bounded as ListJobs bounds them, so that an out-of-range number is named before it is cut to an int32.
  if (request.has_param("limit")) {
    list.set_limit(int(integer_parameter("limit", request.get_param_value("limit"), 0, 1000)));
  }
  if (request.has_param("pageSize")) {
    list.set_page_size(int(integer_parameter("pageSize", request.get_param_value("pageSize"), 0, 1000)));
  }
  if (request.has_param("pageToken")) list.set_page_token(request.get_param_value("pageToken"));
  if (const std::vector<std::string> names = query_values(request, "name"); !names.empty()) {
    list.set_name(names.front());  // as sent, '=' included (check_query_parameters allows it once)
  }
  const bool can_match = add_label_filters(request, list);
  v1::ListJobsResponse page = context.backend.list_job_page(list);  // checks the other parameters either way
  if (!can_match) page = v1::ListJobsResponse();
  response.set_content(to_json(page), "application/json");
}

void handle_get_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  set_job_response(response, context.backend.get_job(checked_job_id(request)));
}

void handle_delete_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  // Only a finished job: an unfinished one is refused (409 failed_precondition), as gRPC's DeleteJob refuses it.
  // (DELETE cancelled an unfinished job before POST :cancel existed; a DELETE that answers 2xx must leave the
  // job gone, as clients and API fuzzers expect of it.)
  context.backend.delete_job(checked_job_id(request));
  response.status = 204;
}

void handle_cancel_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  set_job_response(response, context.backend.cancel_job(checked_job_id(request)));
}

void handle_requeue_job(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  set_job_response(response, context.backend.requeue_job(checked_job_id(request)));
}

}  // namespace dacrt::server
