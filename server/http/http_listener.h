// HttpListener: httplib::Server with the two things cpp-httplib 0.11.4 (Debian 12) gets wrong for this service:
// its listen backlog, and connections that go on after an answer sent before the request's body was read.
#pragma once

#include <string>

#include <httplib.h>

namespace dacrt::server {

/// Marks the request being answered on this thread: its answer closes the connection ("Connection: close", and
/// the connection loop stops reading requests from it). For answers sent before the body was read (an early
/// refusal) or before the headers were (an unknown method, a malformed request line): what follows on the
/// connection is body or header bytes, not a request, and reading it as one gave phantom 400 and 414 answers.
void close_connection_after_answer(httplib::Response& response);

/// "ip:port" of the client whose connection this thread is serving ("" outside a connection).
const std::string& current_connection_peer();

class HttpListener : public httplib::Server {
 public:
  /// cpp-httplib listens with a backlog of 5: a burst of connections (20 clients at once) overflows the accept
  /// queue and the kernel drops or resets some of them. listen() on a socket that listens sets the new backlog.
  void widen_backlog();

 private:
  /// httplib's keep-alive loop, with one change: it stops after an answer marked by
  /// close_connection_after_answer(), then closes the connection lingeringly (see the .cpp).
  bool process_and_close_socket(socket_t socket) override;
};

}  // namespace dacrt::server
