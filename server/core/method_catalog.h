#pragma once
// GET /v1/methods (ListMethods): what a client can ask for without reading the docs. Each method with every
// RenderJob parameter, its default (job_defaults.h) and its bounds (this server's limits).

#include "dacrt/v1/render.pb.h"
#include "server/core/job_validation.h"

namespace dacrt::server {

v1::ListMethodsResponse method_catalog(const JobBounds& bounds);

}  // namespace dacrt::server
