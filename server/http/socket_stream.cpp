#include "server/http/socket_stream.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>

namespace dacrt::server {
namespace {

bool wait_for(socket_t socket, short events, std::chrono::microseconds timeout) {
  pollfd descriptor{socket, events, 0};
  const int milliseconds = int(std::chrono::ceil<std::chrono::milliseconds>(timeout).count());
  int ready = 0;
  do {
    ready = ::poll(&descriptor, 1, milliseconds);
  } while (ready < 0 && errno == EINTR);
  // POLLHUP and POLLERR count as ready: the read or write that follows reports the end or the error.
  return ready > 0;
}

void numeric_address(const sockaddr_storage& address, socklen_t length, std::string& ip, int& port) {
  char host[NI_MAXHOST] = {};
  char service[NI_MAXSERV] = {};
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, service,
                    sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(service);
  }
}

}  // namespace

bool wait_readable(socket_t socket, std::chrono::microseconds timeout) { return wait_for(socket, POLLIN, timeout); }
bool wait_writable(socket_t socket, std::chrono::microseconds timeout) { return wait_for(socket, POLLOUT, timeout); }

SocketStream::SocketStream(socket_t socket, std::chrono::microseconds read_timeout,
                           std::chrono::microseconds write_timeout)
    : socket_(socket), read_timeout_(read_timeout), write_timeout_(write_timeout) {}

bool SocketStream::is_readable() const { return has_buffered_bytes() || wait_readable(socket_, read_timeout_); }

bool SocketStream::is_writable() const { return wait_writable(socket_, write_timeout_); }

ssize_t SocketStream::read(char* destination, size_t size) {
  if (!has_buffered_bytes()) {
    if (!wait_readable(socket_, read_timeout_)) return -1;
    ssize_t received = 0;
    do {
      received = ::recv(socket_, buffer_.data(), buffer_.size(), 0);
    } while (received < 0 && errno == EINTR);
    if (received <= 0) return received;
    buffer_begin_ = 0;
    buffer_end_ = size_t(received);
  }
  const size_t copied = std::min(size, buffer_end_ - buffer_begin_);
  std::memcpy(destination, buffer_.data() + buffer_begin_, copied);
  buffer_begin_ += copied;
  return ssize_t(copied);
}

ssize_t SocketStream::write(const char* source, size_t size) {
  if (!is_writable()) return -1;
  ssize_t sent = 0;
  do {
    sent = ::send(socket_, source, size, MSG_NOSIGNAL);  // a closed peer is an error here, not a SIGPIPE
  } while (sent < 0 && errno == EINTR);
  return sent;
}

void SocketStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getpeername(socket_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    numeric_address(address, length, ip, port);
  }
}

void SocketStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getsockname(socket_, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    numeric_address(address, length, ip, port);
  }
}

}  // namespace dacrt::server
