// GET /v1/jobs/{id}/events: server-sent events (text/event-stream), one "job" event with the Job as JSON now and
// after every change of state or progress, ending after a final state. Changes that come faster than the client
// reads are merged (each event carries the newest snapshot), so a slow client never holds back a render.
#include <memory>

#include "server/http/http_errors.h"
#include "server/http/http_handlers.h"
#include "server/http/proto_json.h"
#include "server/http/request_parsing.h"

namespace dacrt::server {
namespace {

using Clock = std::chrono::steady_clock;

/// How long one wait for a change lasts before the stream looks at `stopping` and the keep-alive clock again.
constexpr std::chrono::milliseconds kWaitSlice{250};

/// Where a stream ends. CANCELLING is not final: the stream goes on to the CANCELLED that follows it.
bool is_final(v1::JobState state) {
  return state == v1::JOB_STATE_SUCCEEDED || state == v1::JOB_STATE_FAILED || state == v1::JOB_STATE_CANCELLED;
}

std::string job_event(const JobSnapshot& snapshot) {
  // to_json prints one line, so the data field needs no splitting.
  return "id: " + std::to_string(snapshot.version) + "\nevent: job\ndata: " + to_json(snapshot.job) + "\n\n";
}

struct StreamState {
  std::string job_id;
  uint64_t seen_version = 0;
  std::string pending;  ///< the first event, prepared in the handler (so that an unknown job is a plain 404)
  Clock::time_point last_write = Clock::now();
};

}  // namespace

void handle_job_events(HttpContext& context, const httplib::Request& request, httplib::Response& response) {
  check_query_parameters(request, {});
  auto state = std::make_shared<StreamState>();
  state->job_id = checked_job_id(request);
  const JobSnapshot first = context.backend.wait_for_change(state->job_id, 0, std::chrono::milliseconds(0));
  state->seen_version = first.version;
  state->pending = "retry: 2000\n" + job_event(first);
  const bool already_final = is_final(first.job.state());

  // Each open stream holds one thread of the server's pool; leave the rest for ordinary requests.
  if (context.open_event_streams.fetch_add(1) >= context.max_event_streams) {
    context.open_event_streams.fetch_sub(1);
    throw ApiError(ErrorCode::resource_exhausted,
                   "too many open event streams (" + std::to_string(context.max_event_streams) + "); poll GET /v1/jobs/" +
                       state->job_id + " or retry later",
                   "", 5);
  }
  response.set_header("Cache-Control", "no-cache");
  response.set_header("X-Accel-Buffering", "no");  // proxies (nginx) would otherwise hold events back
  response.set_chunked_content_provider(
      "text/event-stream",
      [&context, state, already_final](size_t /*offset*/, httplib::DataSink& sink) {
        try {
          if (!state->pending.empty()) {
            const bool written = sink.write(state->pending.data(), state->pending.size());
            state->pending.clear();
            state->last_write = Clock::now();
            if (written && already_final) sink.done();
            return written;
          }
          while (!context.stopping.load()) {
            const JobSnapshot snapshot = context.backend.wait_for_change(state->job_id, state->seen_version, kWaitSlice);
            if (snapshot.version != state->seen_version) {
              state->seen_version = snapshot.version;
              const std::string event = job_event(snapshot);
              if (!sink.write(event.data(), event.size())) return false;
              state->last_write = Clock::now();
              if (is_final(snapshot.job.state())) sink.done();
              return true;
            }
            if (Clock::now() - state->last_write >= context.event_keepalive_interval) {
              static const std::string keepalive = ": keep-alive\n\n";
              state->last_write = Clock::now();
              return sink.write(keepalive.data(), keepalive.size());
            }
            if (!sink.is_writable()) return false;  // the client went away
          }
          // The server stops. httplib cuts the stream once this returns (it ends chunked streams without their
          // last chunk when its listener is closed); clients reconnect after the retry: interval.
          sink.done();
          return true;
        } catch (const std::exception&) {
          return false;  // the job vanished or the backend stopped: cut the stream
        }
      },
      [&context](bool /*success*/) { context.open_event_streams.fetch_sub(1); });
}

}  // namespace dacrt::server
