#include "server/server_options.h"

#include <cctype>
#include <cstdint>
#include <stdexcept>

#include "command_line/command_line_parser.h"
#include "command_line/option_checks.h"

namespace dacrt::server {
namespace {

using command_line::add_integer;

const char* kUsage = R"(usage: dacrt-server --data-dir DIR [options]

The dacrt render service: an HTTP API (JSON in the proto3 mapping of proto/dacrt/v1/render.proto, documented in
proto/openapi.yaml) and the gRPC RenderService, over one job queue and one data folder. An option given twice
takes its last value.)";

const char* kFooter = R"(Once both listeners are bound it prints one line, "dacrt-server: listening http=HOST:PORT grpc=HOST:PORT".
SIGTERM or SIGINT stops it gracefully; running jobs are run again at the next start.
Exit status: 0 after a graceful stop, 2 for bad arguments, 1 for other errors.)";

/// What the command line holds as text until it is checked (addresses, the upload size in MiB).
struct RawArguments {
  std::string http, grpc;
  uint64_t max_upload_mb = 0;
  uint64_t max_texture_mb = 0;
};

/// Declares every option on `app`, bound to `o` and `raw`; the defaults --help shows are the values they hold.
void add_options(CLI::App& app, ServerOptions& o, RawArguments& raw) {
  ServiceLimits& limits = o.config.limits;
  raw.http = o.http.to_string();
  raw.grpc = o.grpc.to_string();
  raw.max_upload_mb = limits.max_upload_bytes >> 20;
  raw.max_texture_mb = limits.max_texture_bytes >> 20;
  command_line::configure_app(app, kUsage, kFooter);
  app.add_flag("-h,--help", o.help, "print this help and exit");
  app.add_flag("--version", o.version, "print the version and exit");
  app.add_option("--data-dir", o.config.data_dir,
                 "where scenes, jobs and their outputs are kept (created when missing; required)")
      ->option_text("DIR");
  app.add_option("--listen", raw.http, "HTTP address; port 0: any free port; IPv6 hosts in brackets")
      ->option_text("HOST:PORT")
      ->capture_default_str();
  app.add_option("--grpc-listen", raw.grpc, "gRPC address; port 0: any free port")
      ->option_text("HOST:PORT")
      ->capture_default_str();
  app.add_option("--token", o.token,
                 "require \"Authorization: Bearer T\" on every call but GET /healthz\n"
                 "(default: the environment variable DACRT_SERVER_TOKEN; unset: no authentication)")
      ->option_text("T");
  add_integer(app, "--workers", o.config.workers, 1, 256, "N", "jobs rendered at once");
  add_integer(app, "--threads-per-job", o.config.threads_per_job, 0, 4096, "N",
              "threads of a job that asks for 0; 0 = hardware threads / workers");
  add_integer<uint64_t>(app, "--max-upload-mb", raw.max_upload_mb, 1, 65536, "N",
                        "largest scene upload in MiB, all files together, an archive's decompressed");
  add_integer<uint64_t>(app, "--max-upload-files", limits.max_upload_files, 1, 1'000'000, "N",
                        "most files in one upload, or entries in an uploaded archive");
  // The image readers' own ceiling (engine/image/image_io.h: kMaxImagePixels, 2^28).
  add_integer<int64_t>(app, "--max-texture-pixels", limits.max_texture_pixels, 1, int64_t(1) << 28, "N",
                       "largest texture of an uploaded scene, width * height; larger ones are ignored\n"
                       "with a warning");
  add_integer<uint64_t>(app, "--max-texture-mb", raw.max_texture_mb, 1, 1 << 20, "N",
                        "decoded textures of one scene together, in MiB (16 bytes a pixel); textures past\n"
                        "it are ignored with a warning");
  add_integer(app, "--max-queued-jobs", limits.max_queued_jobs, 1, 1'000'000, "N",
              "queued jobs before submissions get 429");
  // The renderer's own ceiling: 16384^2 pixels x 65536 spp.
  add_integer<uint64_t>(app, "--max-pixel-samples", limits.max_pixel_samples, 1, uint64_t(1) << 44, "N",
                        "largest width * height * spp of a job");
  add_integer(app, "--max-bounces", limits.max_bounces, 0, 64, "N", "largest bounces of a job");
  add_integer(app, "--request-timeout", limits.request_timeout_seconds, 1, 3600, "S",
              "seconds to read a request or write a response");
  add_integer(app, "--keep-finished-jobs", o.config.keep_finished_jobs, 0, 100'000'000, "N",
              "keep the newest N finished jobs, remove older ones with their files (0: all)");
  add_integer(app, "--keep-days", o.config.keep_days, 0, 36500, "D",
              "remove finished jobs D days after they finished (0: never)");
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
  address.port = command_line::parse_integer<int>(option + " (port)", port_text, 0, 65535);
  return address;
}

ServerOptions parse_server_options(const std::vector<std::string>& args, const char* environment_token) {
  ServerOptions options;
  RawArguments raw;
  CLI::App app("", "dacrt-server");
  add_options(app, options, raw);
  // A later value wins (configure_app), so that wrappers (scripts/run_server.sh, the Docker entrypoint) can set
  // defaults that the user's own arguments override.
  command_line::parse_arguments(app, args, " (dacrt-server takes no positional arguments)");
  const bool token_given = app.count("--token") > 0;
  if (app.count("--data-dir") && options.config.data_dir.empty()) throw std::invalid_argument("--data-dir: empty path");
  if (token_given && options.token.empty()) throw std::invalid_argument("--token: empty token");
  options.http = parse_listen_address("--listen", raw.http);
  options.grpc = parse_listen_address("--grpc-listen", raw.grpc);
  options.config.limits.max_upload_bytes = raw.max_upload_mb << 20;
  options.config.limits.max_texture_bytes = raw.max_texture_mb << 20;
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
  ServerOptions defaults;
  RawArguments raw;
  CLI::App app("", "dacrt-server");
  add_options(app, defaults, raw);
  return app.help();
}

}  // namespace dacrt::server
