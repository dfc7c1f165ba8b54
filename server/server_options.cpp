#include "server/server_options.h"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <set>
#include <stdexcept>

namespace dacrt::server {
namespace {

template <typename Int>
Int parse_integer(const std::string& option, const std::string& text, Int lo, Int hi) {
  Int value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "[" + std::to_string(lo).
  std::string range = "[";
  range += std::to_string(lo);
  range += ", ";
  range += std::to_string(hi);
  range += "]";
  if (text.empty()) throw std::invalid_argument(option + ": empty value, expected an integer in " + range);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && ptr == end && (value < lo || value > hi))) {
    throw std::invalid_argument(option + ": " + text + " is out of range " + range);
  }
  if (ec != std::errc() || ptr != end) throw std::invalid_argument(option + ": '" + text + "' is not an integer");
  return value;
}

}  // namespace

std::string ListenAddress::to_string(int port_override) const {
  const int shown_port = port_override >= 0 ? port_override : port;
  const bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(shown_port);
}

ListenAddress parse_listen_address(const std::string& option, const std::string& text) {
  ListenAddress address;
  std::string port_text;
  if (text.starts_with("[")) {
    const size_t close = text.find(']');
    if (close == std::string::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      throw std::invalid_argument(option + ": '" + text + "' is not [IPV6]:PORT");
    }
    address.host = text.substr(1, close - 1);
    port_text = text.substr(close + 2);
  } else {
    const size_t colon = text.rfind(':');
    if (colon == std::string::npos || text.find(':') != colon) {
      throw std::invalid_argument(option + ": '" + text + "' is not HOST:PORT (IPv6 hosts go in brackets)");
    }
    address.host = text.substr(0, colon);
    port_text = text.substr(colon + 1);
  }
  if (address.host.empty()) throw std::invalid_argument(option + ": '" + text + "' has no host");
  for (const char c : address.host) {
    // Host names, IPv4 and IPv6 literals: nothing that could smuggle spaces or control characters into logs.
    const bool allowed = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' || c == '_';
    if (!allowed) throw std::invalid_argument(option + ": '" + text + "' has a bad character in its host");
  }
  address.port = parse_integer<int>(option + " (port)", port_text, 0, 65535);
  return address;
}

ServerOptions parse_server_options(const std::vector<std::string>& args, const char* environment_token) {
  ServerOptions options;
  bool token_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string option = args[i];
    std::string value;
    bool has_inline_value = false;
    if (const size_t eq = option.find('='); option.starts_with("--") && eq != std::string::npos) {
      value = option.substr(eq + 1);
      option = option.substr(0, eq);
      has_inline_value = true;
    }
    if (option == "--help" || option == "-h") {
      options.help = true;
      continue;
    }
    if (option == "--version") {
      options.version = true;
      continue;
    }
    static const std::set<std::string> known{
        "--listen",         "--grpc-listen",       "--data-dir",         "--token",
        "--workers",        "--threads-per-job",   "--max-upload-mb",    "--max-queued-jobs",
        "--max-pixel-samples", "--max-bounces",    "--request-timeout",  "--keep-finished-jobs",
        "--keep-days"};
    if (!known.contains(option)) {
      throw std::invalid_argument(option.starts_with("-") ? option + ": unknown option"
                                                          : "'" + option + "': unexpected argument");
    }
    // A later value wins, so that wrappers (scripts/run_server.sh, the Docker entrypoint) can set defaults that
    // the user's own arguments override.
    if (!has_inline_value) {
      if (i + 1 >= args.size()) throw std::invalid_argument(option + ": missing value");
      value = args[++i];
    }

    ServiceLimits& limits = options.config.limits;
    if (option == "--listen") {
      options.http = parse_listen_address(option, value);
    } else if (option == "--grpc-listen") {
      options.grpc = parse_listen_address(option, value);
    } else if (option == "--data-dir") {
      if (value.empty()) throw std::invalid_argument("--data-dir: empty path");
      options.config.data_dir = value;
    } else if (option == "--token") {
      if (value.empty()) throw std::invalid_argument("--token: empty token");
      options.token = value;
      token_given = true;
    } else if (option == "--workers") {
      options.config.workers = parse_integer<int>(option, value, 1, 256);
    } else if (option == "--threads-per-job") {
      options.config.threads_per_job = parse_integer<int>(option, value, 0, 4096);
    } else if (option == "--max-upload-mb") {
      limits.max_upload_bytes = parse_integer<uint64_t>(option, value, 1, 65536) << 20;
    } else if (option == "--max-queued-jobs") {
      limits.max_queued_jobs = parse_integer<int>(option, value, 1, 1'000'000);
    } else if (option == "--max-pixel-samples") {
      // The renderer's own ceiling: 16384^2 pixels x 65536 spp.
      limits.max_pixel_samples = parse_integer<uint64_t>(option, value, 1, uint64_t(1) << 44);
    } else if (option == "--max-bounces") {
      limits.max_bounces = parse_integer<int>(option, value, 0, 64);
    } else if (option == "--request-timeout") {
      limits.request_timeout_seconds = parse_integer<int>(option, value, 1, 3600);
    } else if (option == "--keep-finished-jobs") {
      options.config.keep_finished_jobs = parse_integer<int>(option, value, 0, 100'000'000);
    } else if (option == "--keep-days") {
      options.config.keep_days = parse_integer<int>(option, value, 0, 36500);
    }
  }
  if (options.help || options.version) return options;
  if (options.config.data_dir.empty()) throw std::invalid_argument("--data-dir: required (where scenes and jobs live)");
  if (!token_given && environment_token != nullptr && *environment_token != '\0') {
    options.token = environment_token;
  }
  for (const char c : options.token) {
    // The token travels in an HTTP header and gRPC metadata: printable ASCII without spaces only.
    if (c <= ' ' || c > '~') {
      throw std::invalid_argument(std::string(token_given ? "--token" : "DACRT_SERVER_TOKEN") +
                                  ": only printable ASCII characters without spaces are allowed");
    }
  }
  return options;
}

std::string server_usage() {
  return R"(usage: dacrt-server --data-dir DIR [options]

The dacrt render service: an HTTP API (JSON in the proto3 mapping of proto/dacrt/v1/render.proto, documented in
proto/openapi.yaml) and the gRPC RenderService, over one job queue and one data folder.

  --data-dir DIR            where scenes, jobs and their outputs are kept (created when missing; required)
  --listen HOST:PORT        HTTP address (default 127.0.0.1:8080; port 0: any free port)
  --grpc-listen HOST:PORT   gRPC address (default 127.0.0.1:50051; port 0: any free port)
  --token T                 require "Authorization: Bearer T" on every call but GET /healthz
                            (default: the environment variable DACRT_SERVER_TOKEN; unset: no authentication)
  --workers N               jobs rendered at once (default 1)
  --threads-per-job N       threads of a job that asks for 0 (default 0: hardware threads / workers)
  --max-upload-mb N         largest scene upload, all files together (default 256)
  --max-queued-jobs N       queued jobs before submissions get 429 (default 256)
  --max-pixel-samples N     largest width * height * spp of a job (default 268435456)
  --max-bounces N           largest bounces of a job (default 32)
  --request-timeout S       seconds to read a request or write a response (default 30)
  --keep-finished-jobs N    keep the newest N finished jobs, remove older ones with their files (default 0: all)
  --keep-days D             remove finished jobs D days after they finished (default 0: never)
  --help, --version

Once both listeners are bound it prints one line, "dacrt-server: listening http=HOST:PORT grpc=HOST:PORT".
SIGTERM or SIGINT stops it gracefully; running jobs are run again at the next start.
)";
}

}  // namespace dacrt::server
