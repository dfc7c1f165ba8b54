// start_grpc_server: builds the gRPC server around GrpcRenderService with the service's transport limits. The
// server, not the caller, owns the service object (through a builder plugin, the way gRPC's own reflection
// service is attached), so the one handle returned is all a caller keeps.
#include "server/grpc/grpc_service.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/impl/server_builder_option.h>
#include <grpcpp/impl/server_builder_plugin.h>
#include <grpcpp/impl/server_initializer.h>
#include <grpcpp/resource_quota.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>

#include "server/grpc/grpc_render_service.h"

namespace dacrt::server {
namespace {

/// A single request message (an upload chunk is the largest): clients send scenes in chunks below this.
constexpr int kMaxReceiveMessageBytes = 8 << 20;
/// Keepalive: ping a connection after a minute without traffic and drop it when no answer comes in 20 s, so
/// that the watch streams of clients that vanished (no FIN) end. Clients may ping us every 10 s.
constexpr int kKeepaliveTimeMs = 60'000;
constexpr int kKeepaliveTimeoutMs = 20'000;
constexpr int kMinClientPingIntervalMs = 10'000;
constexpr int kMaxConcurrentStreamsPerConnection = 100;

/// Hands a service to the server being built, which then keeps it alive as long as itself.
class OwnedServicePlugin final : public grpc::ServerBuilderPlugin {
 public:
  explicit OwnedServicePlugin(std::shared_ptr<grpc::Service> service) : service_(std::move(service)) {}
  std::string name() override { return "dacrt_owned_service"; }
  void InitServer(grpc::ServerInitializer* initializer) override {
    if (!initializer->RegisterService(service_)) throw std::runtime_error("cannot register the gRPC RenderService");
  }
  void Finish(grpc::ServerInitializer*) override {}
  void ChangeArguments(const std::string&, void*) override {}
  // Tells the builder to set up the synchronous server's threads although no service was registered with it.
  bool has_sync_methods() const override { return true; }

 private:
  std::shared_ptr<grpc::Service> service_;
};

class OwnedServiceOption final : public grpc::ServerBuilderOption {
 public:
  explicit OwnedServiceOption(std::shared_ptr<grpc::Service> service) : service_(std::move(service)) {}
  void UpdateArguments(grpc::ChannelArguments*) override {}
  void UpdatePlugins(std::vector<std::unique_ptr<grpc::ServerBuilderPlugin>>* plugins) override {
    plugins->push_back(std::make_unique<OwnedServicePlugin>(service_));
  }

 private:
  std::shared_ptr<grpc::Service> service_;
};

/// Refuses what gRPC would take and misread: it binds "127.0.0.1:99999" as port 34463 (the number modulo 2^16).
/// HOST may be a name, an IPv4 address or a bracketed IPv6 one; PORT is decimal, 0 (a free port) to 65535.
void require_host_and_port(const std::string& address) {
  const size_t colon = address.rfind(':');
  const std::string port = colon == std::string::npos ? std::string() : address.substr(colon + 1);
  const bool port_ok = !port.empty() && port.size() <= 5 &&
                       port.find_first_not_of("0123456789") == std::string::npos && std::stoi(port) <= 65535;
  if (colon == 0 || !port_ok)
    throw std::runtime_error("cannot listen for gRPC on \"" + address +
                             "\": expected HOST:PORT with PORT a number in 0..65535");
}

}  // namespace

std::unique_ptr<grpc::Server> start_grpc_server(Backend& backend, const std::string& address,
                                                const std::string& token, int* bound_port) {
  // grpc.health.v1.Health answers SERVING for the server as a whole, without a token (like GET /healthz), and
  // server reflection lets grpcurl and similar tools list and call the service without the .proto file (the
  // schema is public; the calls still need the token).
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();

  require_host_and_port(address);
  grpc::ServerBuilder builder;
  int port = 0;
  // Plain TCP, like the HTTP listener: TLS belongs to a proxy in front (the server listens on 127.0.0.1 by
  // default).
  builder.AddListeningPort(address, grpc::InsecureServerCredentials(), &port);
  builder.SetOption(std::make_unique<OwnedServiceOption>(std::make_shared<GrpcRenderService>(backend, token)));
  builder.SetMaxReceiveMessageSize(kMaxReceiveMessageBytes);
  grpc::ResourceQuota quota("dacrt-grpc");
  quota.SetMaxThreads(kMaxGrpcServerThreads);
  builder.SetResourceQuota(quota);
  // Without this, Linux lets a second server bind the same port (SO_REUSEPORT) and share its traffic.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, kKeepaliveTimeMs);
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, kKeepaliveTimeoutMs);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, kMinClientPingIntervalMs);
  builder.AddChannelArgument(GRPC_ARG_MAX_CONCURRENT_STREAMS, kMaxConcurrentStreamsPerConnection);

  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    if (server) server->Shutdown();
    throw std::runtime_error("cannot listen for gRPC on " + address +
                             " (the port is in use, or HOST is not an address of this machine)");
  }
  if (bound_port) *bound_port = port;
  return server;
}

}  // namespace dacrt::server
