// SocketStream: the httplib::Stream of one accepted TCP connection, for HttpListener's own connection loop
// (cpp-httplib 0.11.4 keeps its own stream class out of its header). Reads are buffered (httplib reads a request
// line and its headers a byte at a time) and wait at most the read timeout; writes wait at most the write timeout.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>

#include <httplib.h>

namespace dacrt::server {

class SocketStream final : public httplib::Stream {
 public:
  SocketStream(socket_t socket, std::chrono::microseconds read_timeout, std::chrono::microseconds write_timeout);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* destination, size_t size) override;
  ssize_t write(const char* source, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return socket_; }

  /// Whether bytes of a next request already wait in the buffer (a pipelining client).
  bool has_buffered_bytes() const { return buffer_begin_ < buffer_end_; }

 private:
  socket_t socket_;
  std::chrono::microseconds read_timeout_;
  std::chrono::microseconds write_timeout_;
  std::array<char, 16384> buffer_{};
  size_t buffer_begin_ = 0;
  size_t buffer_end_ = 0;
};

/// Waits until the socket can be read (or written), at most `timeout`: poll(2), retried after EINTR.
bool wait_readable(socket_t socket, std::chrono::microseconds timeout);
bool wait_writable(socket_t socket, std::chrono::microseconds timeout);

}  // namespace dacrt::server
