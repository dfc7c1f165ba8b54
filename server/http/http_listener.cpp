#include "server/http/http_listener.h"

#include <sys/socket.h>
#include <unistd.h>

#include <chrono>

#include "server/http/socket_stream.h"

namespace dacrt::server {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// httplib answers a request on the pool thread that serves its connection, from the first byte to the log line:
// a handler's mark reaches the connection loop in a thread_local.
thread_local bool close_after_answer = false;
thread_local std::string connection_peer;

/// After an answer sent before the body was read, the client may still be sending it. Closing a socket with
/// unread bytes makes the kernel send a reset, which can destroy the answer in the client's receive buffer
/// before it is read; so, as web servers do ("lingering close"), send our end first, then read and drop what
/// still comes until the client closes, it pauses for `quiet`, or `at_most` has passed.
void close_lingeringly(socket_t socket) {
  constexpr auto quiet = 1s;
  constexpr auto at_most = 5s;
  ::shutdown(socket, SHUT_WR);
  const Clock::time_point deadline = Clock::now() + at_most;
  char sink[16384];
  while (Clock::now() < deadline && wait_readable(socket, quiet)) {
    if (::recv(socket, sink, sizeof sink, 0) <= 0) break;
  }
}

}  // namespace

void close_connection_after_answer(httplib::Response& response) {
  response.set_header("Connection", "close");
  close_after_answer = true;
}

const std::string& current_connection_peer() { return connection_peer; }

void HttpListener::widen_backlog() {
  const socket_t socket = svr_sock_;
  if (socket != INVALID_SOCKET) ::listen(socket, SOMAXCONN);
}

bool HttpListener::process_and_close_socket(socket_t socket) {
  const auto seconds = [](time_t s, time_t us) { return std::chrono::seconds(s) + std::chrono::microseconds(us); };
  SocketStream stream(socket, seconds(read_timeout_sec_, read_timeout_usec_),
                      seconds(write_timeout_sec_, write_timeout_usec_));
  std::string ip;
  int port = -1;
  stream.get_remote_ip_and_port(ip, port);
  connection_peer = ip.empty() ? "" : ip + ":" + std::to_string(port);
  // As httplib's own loop: at most keep_alive_max_count_ requests, each awaited at most keep_alive_timeout_sec_,
  // in short waits so that stop() is seen soon.
  bool answered = false;
  bool lingering = false;
  for (size_t count = keep_alive_max_count_; count > 0 && svr_sock_ != INVALID_SOCKET; --count) {
    const Clock::time_point idle_deadline = Clock::now() + std::chrono::seconds(keep_alive_timeout_sec_);
    bool request_waiting = stream.has_buffered_bytes();
    while (!request_waiting && svr_sock_ != INVALID_SOCKET && Clock::now() < idle_deadline) {
      request_waiting = wait_readable(socket, 100ms);
    }
    if (!request_waiting || svr_sock_ == INVALID_SOCKET) break;
    close_after_answer = false;
    bool connection_closed = false;
    answered = process_request(stream, count == 1, connection_closed, nullptr);
    if (close_after_answer) {
      close_after_answer = false;
      lingering = true;
      break;
    }
    if (!answered || connection_closed) break;
  }
  if (lingering) {
    close_lingeringly(socket);
  } else {
    ::shutdown(socket, SHUT_RDWR);
  }
  ::close(socket);
  connection_peer.clear();
  return answered;
}

}  // namespace dacrt::server
