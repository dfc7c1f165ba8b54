#pragma once
// The gRPC transport of the render service: RenderService of proto/dacrt/v1/render.proto served over a Backend,
// on its own port beside the HTTP API (dacrt-server starts both).

#include <memory>
#include <string>

#include <grpcpp/server.h>

#include "server/core/backend.h"

namespace dacrt::server {

/// Calls in flight at once on one server, each on a thread of gRPC's synchronous server (a WatchJob holds one for
/// as long as it watches); beyond this, new calls get RESOURCE_EXHAUSTED ("Server Threadpool Exhausted") rather
/// than the process spawning threads without bound. One thread of the pool polls, so about one call fewer fits.
inline constexpr int kMaxGrpcServerThreads = 64;

/// Builds and starts a gRPC server on `address` ("HOST:PORT"; port 0 picks a free port) that serves RenderService
/// from `backend`, plus the standard health service (grpc.health.v1) and server reflection
/// (grpc.reflection.v1alpha, for grpcurl). With a non-empty `token`, every RenderService call needs the metadata
/// "authorization: Bearer <token>". The port actually bound goes to *bound_port (when not null). `backend` must
/// outlive the server: Shutdown() it first, with a deadline, which also ends open WatchJob streams.
/// Throws std::runtime_error naming `address` when it is not HOST:PORT or cannot be bound.
std::unique_ptr<grpc::Server> start_grpc_server(Backend& backend, const std::string& address,
                                                const std::string& token, int* bound_port);

}  // namespace dacrt::server
