#pragma once
// One line per answered request on stderr: who, what, the status, the bytes sent and how long it took.

#include <string>

#include <httplib.h>

namespace dacrt::server {

/// "http 127.0.0.1:40112 "GET /v1/jobs?limit=2" 200 5123B 1.4ms"; milliseconds < 0 print as "-". Bytes of the
/// body (or of a file streamed with its length; "-" for a stream of unknown length). Characters outside printable
/// ASCII in the target are printed as '?', so a request cannot forge log lines. `connection_peer` ("ip:port") names
/// the client of a request that httplib refused before filling in its address.
std::string access_log_line(const httplib::Request& request, const httplib::Response& response, double milliseconds,
                            const std::string& connection_peer = {});

}  // namespace dacrt::server
