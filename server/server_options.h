#pragma once
// The command line of dacrt-server: the two listen addresses, the bearer token and the ServiceConfig (data folder,
// workers, limits).

#include <string>
#include <vector>

#include "server/core/service_config.h"

namespace dacrt::server {

/// HOST:PORT as given on the command line; port 0 asks the system for a free one. IPv6 hosts are written in
/// brackets ("[::1]:8080"); `host` keeps them without.
struct ListenAddress {
  std::string host;
  int port = 0;

  /// "HOST:PORT" with `port_override` (the port actually bound) when it is not negative; IPv6 hosts in brackets.
  std::string to_string(int port_override = -1) const;
};

struct ServerOptions {
  ServiceConfig config;
  ListenAddress http{"127.0.0.1", 8080};
  ListenAddress grpc{"127.0.0.1", 50051};
  std::string token;  ///< empty: no authentication
  bool help = false;
  bool version = false;
};

/// Parses argv[1..]; `environment_token` is DACRT_SERVER_TOKEN (nullptr when unset), used when --token is not
/// given. An option given twice takes its last value. Throws std::invalid_argument whose message names the bad argument and what is wrong with it.
ServerOptions parse_server_options(const std::vector<std::string>& args, const char* environment_token);

/// "HOST:PORT" -> ListenAddress; `option` names the argument in errors. Throws std::invalid_argument.
ListenAddress parse_listen_address(const std::string& option, const std::string& text);

std::string server_usage();

}  // namespace dacrt::server
