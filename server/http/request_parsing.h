#pragma once
// The small checks every route makes on the parts of a request that are not its JSON body: the query string
// (only the parameters a route knows, each once), the media type, a body read up to a limit, and ids in paths.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <httplib.h>

namespace dacrt::server {

/// Refuses (400, naming it) a query parameter not in `known` or one given twice, unless it is in `repeatable`
/// (which must be in `known` too).
void check_query_parameters(const httplib::Request& request, const std::set<std::string>& known,
                            const std::set<std::string>& repeatable = {});

/// The Content-Type without parameters, in lower case ("application/json; charset=utf-8" -> "application/json");
/// empty when there is none.
std::string media_type(const httplib::Request& request);

/// Refuses with 415 unless the media type is application/json (any charset parameter is fine; UTF-8 is checked
/// by the JSON parser).
void require_json_content(const httplib::Request& request);

/// Reads the whole body through `reader`, refusing with 413 once it passes `limit` bytes (a chunked body has
/// no Content-Length to check up front) and with 400 when the connection fails mid-body.
std::string read_body(const httplib::ContentReader& reader, uint64_t limit);

/// Ids from the path: refused with 404 unless they have the id's form (no lookup, and never a path, is made
/// from anything else).
std::string checked_job_id(const httplib::Request& request);
/// The {frame} of a frame route (the second path parameter): a frame number, decimal digits; else
/// ApiError(not_found) naming "frame".
int checked_frame_number(const httplib::Request& request);
std::string checked_scene_id(const httplib::Request& request);

/// Every value of the query parameter `name`, percent-decoded, in order, read from the request target itself:
/// httplib keeps only what follows a value's last '=' ("label=show=tide" would be "tide"), and a value may hold
/// '=' (label filters are key=value).
std::vector<std::string> query_values(const httplib::Request& request, const std::string& name);

/// A parameter that must be a whole number in [lo, hi] (400 naming it otherwise).
int64_t integer_parameter(const std::string& name, const std::string& text, int64_t lo, int64_t hi);

}  // namespace dacrt::server
