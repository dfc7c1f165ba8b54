openapi: 3.0.3
# The HTTP API of dacrt-server. Bodies are the proto3 JSON mapping of proto/dacrt/v1/render.proto (the schema
# lives there once; the schemas below restate its messages for HTTP clients): lowerCamelCase names, enums as their
# names, 64-bit integers as strings on output (strings or numbers on input). A test (tests/server/http/
# openapi_routes_test.cpp) checks that the paths here are exactly the routes the server registers.
info:
  title: dacrt render service
  version: 0.1.0
  description: |
    Upload glTF scenes, submit path-tracing jobs (methods afra, ours, embree), follow their progress and download
    the EXR, a PNG preview and the statistics. The same service is offered over gRPC (dacrt.v1.RenderService).
    Every 4xx and 5xx answer carries the Error body. With --token (or DACRT_SERVER_TOKEN) every route but
    GET /healthz needs "Authorization: Bearer <token>".
servers:
  - url: http://127.0.0.1:8080
security:
  - bearer: []

paths:
  /v1/scenes:
    post:
      operationId: uploadScene
      summary: Upload a scene (content-addressed; uploading the same scene again returns the stored scene)
      description: |
        The body is one of:
        - one .glb (model/gltf-binary, or application/octet-stream unless ?name= ends in an archive suffix), or a
          .gltf with only embedded (data:) buffers (model/gltf+json). It is stored under ?name= when that is a
          plain file name ending in .glb (.gltf), else as scene.glb (scene.gltf).
        - one archive of a model folder: application/zip, application/x-tar, application/gzip (a .tar.gz), or
          application/octet-stream with ?name= ending in .zip, .tar, .tar.gz or .tgz.
        - multipart/form-data: parts with a filename are the scene's files (one .gltf plus the buffers and
          images it names, or a single .glb, or a single archive); one part without a filename may be the field
          `name`, the scene's name (then ?name= must be absent); any other part without a filename is refused.
        File names, archive entries and the glTF's URIs (which resolve against the scene file's folder) are
        relative paths of '/'-separated plain names ("textures/a.png"): "..", ".", an absolute path, a URL or
        drive letter (':' in the first name), a backslash, an empty name or one starting with '.' is refused
        (400). An archive holds exactly one .gltf or .glb at any depth; its files the scene does not name, hidden
        files and __MACOSX/ are not stored (a warning lists them); symbolic links, hard links and devices are
        refused; its decompressed bytes count against the upload limit as they are read (413) and its entries
        against the file limit (413). A buffer that was not sent is refused; a texture that is missing,
        undecodable or over the server's texture limits is a warning on the Scene. A scene that the loader
        refuses is answered 400 with the loader's message.
      parameters:
        - name: name
          in: query
          required: false
          description: |
            the scene's name (Scene.name); default: the archive's file name, else the scene file's name without
            folders, or the folder's name for a generic scene.gltf / scene.glb. For a single-file body it also
            picks the stored file name and, for application/octet-stream, whether the body is an archive.
          schema: {type: string, minLength: 1, maxLength: 128, pattern: '^(?! )(?!.* $)[^\x00-\x1f\x7f-\x9f]+$'}
      requestBody:
        required: true
        content:
          model/gltf-binary:
            schema: {type: string, format: binary}
          application/octet-stream:
            schema: {type: string, format: binary}
          model/gltf+json:
            schema: {type: string, format: binary}
          application/zip:
            schema: {type: string, format: binary}
          application/x-tar:
            schema: {type: string, format: binary}
          application/gzip:
            schema: {type: string, format: binary}
          multipart/form-data:
            schema:
              type: object
              properties:
                name: {type: string, minLength: 1, maxLength: 128, pattern: '^(?! )(?!.* $)[^\x00-\x1f\x7f-\x9f]+$'}
              additionalProperties: {type: string, format: binary}
      responses:
        '201':
          description: stored now
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
        '200':
          description: the same content was already stored
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        default: {$ref: '#/components/responses/Error'}
    get:
      operationId: listScenes
      summary: Every scene, the built-in one first, then uploads by time
      responses:
        '200':
          description: the scenes
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ListScenesResponse'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        default: {$ref: '#/components/responses/Error'}

  /v1/scenes/{id}:
    parameters:
      - $ref: '#/components/parameters/SceneId'
    get:
      operationId: getScene
      summary: One scene
      responses:
        '200':
          description: the scene
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        default: {$ref: '#/components/responses/Error'}
    delete:
      operationId: deleteScene
      summary: Delete an uploaded scene (409 for the built-in scene or one that an unfinished job uses)
      responses:
        '204': {description: deleted}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs:
    post:
      operationId: submitJob
      summary: Submit a render job (fields left out take the defaults GET /v1/methods lists)
      parameters:
        - name: Idempotency-Key
          in: header
          required: false
          description: the same key returns the same job (like the clientToken field, whose place it takes)
          schema: {type: string, maxLength: 128}
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/RenderJob'}
      responses:
        '202':
          description: accepted and queued
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '200':
          description: an idempotent repeat; the existing job as it is now
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '413': {$ref: '#/components/responses/PayloadTooLarge'}
        '415': {$ref: '#/components/responses/UnsupportedMediaType'}
        '429': {$ref: '#/components/responses/TooManyRequests'}
        default: {$ref: '#/components/responses/Error'}
    get:
      operationId: listJobs
      summary: Jobs, newest first
      parameters:
        - name: state
          in: query
          required: false
          description: only jobs in this state; the enum name or its short form (queued, running, ...)
          schema:
            type: string
            enum: [JOB_STATE_QUEUED, JOB_STATE_RUNNING, JOB_STATE_CANCELLING, JOB_STATE_SUCCEEDED, JOB_STATE_FAILED,
                   JOB_STATE_CANCELLED, queued, running, cancelling, succeeded, failed, cancelled]
        - name: limit
          in: query
          required: false
          description: at most this many (0, the default, is all)
          schema: {type: integer, minimum: 0, maximum: 1000000}
      responses:
        '200':
          description: the jobs
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ListJobsResponse'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJob
      summary: A job's state, progress, history, timings and statistics
      responses:
        '200':
          description: the job
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        default: {$ref: '#/components/responses/Error'}
    delete:
      operationId: cancelJob
      summary: Cancel a queued or running job
      description: |
        Answers at once, without waiting for a render. A queued job is returned CANCELLED. A running job is
        returned CANCELLING: the request is recorded (on disk, in its history as "cancel requested by the client")
        and its render is being stopped; poll GET /v1/jobs/{id} or watch /v1/jobs/{id}/events for CANCELLED, which
        follows once the render has stopped and its partial files are removed (a running job never succeeds after
        this). A job that is already CANCELLING is returned unchanged. 409 once the job has succeeded, failed or
        been cancelled.
      responses:
        '200':
          description: the job after the request (CANCELLED when it was queued, CANCELLING when it was running)
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/image.exr:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobImage
      summary: The rendered OpenEXR (32-bit float RGBA, AOV layers when asked for, dacrt/* metadata)
      responses:
        '200':
          description: the file, the same dacrt-render writes for the same job
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            image/x-exr:
              schema: {type: string, format: binary}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotReady'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/stats.json:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobStatistics
      summary: The full statistics report (the file dacrt-render --stats writes)
      responses:
        '200':
          description: the report
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            application/json:
              schema: {type: object, additionalProperties: true}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotReady'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/preview.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobPreview
      summary: A tone-mapped 8-bit sRGB PNG of the image
      responses:
        '200':
          description: the preview
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            image/png:
              schema: {type: string, format: binary}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotReady'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/events:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: watchJob
      summary: Server-sent events of the job's changes
      description: |
        One event now and one after every change of state or progress ("event: job", "id: <version>", "data:
        <the Job as one line of JSON>"); changes faster than the client reads are merged into the newest. The
        stream ends after an event with a final state (succeeded, failed, cancelled; not cancelling, which is
        followed by cancelled). An idle stream gets a comment line (": keep-alive") every 15 s. 429 when too many
        streams are open.
      responses:
        '200':
          description: the event stream
          content:
            text/event-stream:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '429': {$ref: '#/components/responses/TooManyRequests'}
        default: {$ref: '#/components/responses/Error'}

  /v1/methods:
    get:
      operationId: listMethods
      summary: The render methods with every job parameter, its default and its bounds on this server
      responses:
        '200':
          description: the methods
          content:
            application/json:
              schema: {$ref: '#/components/schemas/ListMethodsResponse'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        default: {$ref: '#/components/responses/Error'}

  /healthz:
    get:
      operationId: health
      summary: Liveness and readiness (no token needed)
      security: []
      responses:
        '200':
          description: the data folder is writable and the workers are alive
          content:
            application/json:
              schema:
                type: object
                required: [status]
                properties:
                  status: {type: string, enum: [ok]}
        '503': {$ref: '#/components/responses/Unavailable'}

  /metrics:
    get:
      operationId: metrics
      summary: Prometheus metrics (text exposition format 0.0.4)
      description: |
        dacrt_jobs{state}, dacrt_jobs_submitted_total, dacrt_rays_traced_total{method},
        dacrt_render_seconds_total{method}, dacrt_scenes, dacrt_requests_total{transport,code},
        dacrt_queue_capacity and more.
      responses:
        '200':
          description: the metrics
          content:
            text/plain:
              schema: {type: string}
        '401': {$ref: '#/components/responses/Unauthorized'}
        default: {$ref: '#/components/responses/Error'}

components:
  securitySchemes:
    bearer:
      type: http
      scheme: bearer

  parameters:
    SceneId:
      name: id
      in: path
      required: true
      description: 64 lowercase hex digits (SHA-256 of the uploaded bytes) or a built-in scene's name (cornell)
      schema: {type: string, pattern: '^([0-9a-f]{64}|[a-z][a-z0-9_-]*)$'}
    JobId:
      name: id
      in: path
      required: true
      description: 32 lowercase hex digits
      schema: {type: string, pattern: '^[0-9a-f]{32}$'}

  headers:
    Location:
      description: the path of the created (or found) resource
      schema: {type: string}
    ContentLength:
      schema: {type: integer}

  responses:
    BadRequest:
      description: malformed body, a field out of range, an unknown query parameter, a scene that does not load
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Unauthorized:
      description: missing or wrong bearer token (WWW-Authenticate says Bearer)
      headers:
        WWW-Authenticate: {schema: {type: string}}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    NotFound:
      description: unknown id (or an id not of the id's form), unknown route
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Conflict:
      description: the request conflicts with the stored state (a reused idempotency key, a scene in use, a finished job)
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    NotReady:
      description: the job has not succeeded (code not_ready)
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    PayloadTooLarge:
      description: the body is over the limit (--max-upload-mb for scenes, 1 MiB for JSON)
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    UnsupportedMediaType:
      description: a Content-Type the route does not take
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    TooManyRequests:
      description: the queue (or the event streams) is full; retry after Retry-After seconds
      headers:
        Retry-After: {schema: {type: integer}}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Unavailable:
      description: unhealthy or shutting down
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}
    Error:
      description: any other error (404 unknown route, 405 wrong method with Allow, 500 internal)
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Error'}

  schemas:
    Error:
      type: object
      required: [error]
      properties:
        error:
          type: object
          required: [code, message, field]
          properties:
            code:
              type: string
              enum: [invalid_argument, unauthenticated, not_found, method_not_allowed, conflict, not_ready,
                     payload_too_large, unsupported_media_type, resource_exhausted, unavailable, internal]
            message: {type: string, example: 'width: 0 is outside 1..8192'}
            field:
              type: string
              description: the request field's JSON path (width, sceneId, camera.pose.eye.x), "" when none
      example: {error: {code: invalid_argument, message: 'width: 0 is outside 1..8192', field: width}}

    UInt64:
      type: string
      pattern: '^[0-9]+$'
      description: a 64-bit unsigned integer (a string on output; a string or a number on input)

    Vec3:
      type: object
      properties:
        x: {type: number, format: double}
        y: {type: number, format: double}
        z: {type: number, format: double}
    Bounds:
      type: object
      properties:
        min: {$ref: '#/components/schemas/Vec3'}
        max: {$ref: '#/components/schemas/Vec3'}
    Effect:
      type: object
      properties:
        name: {type: string}
        enabled: {type: boolean}
        reason: {type: string}
    Scene:
      type: object
      properties:
        id: {type: string, description: "SHA-256 of the scene file's bytes, then its buffers' and images' (dacrt/sceneHash without sha256:); a built-in scene's name"}
        name: {type: string, description: the client's name for the scene, or one derived from its files}
        file: {type: string, description: "the scene file's path inside the upload (model/scene.gltf); empty for built-in scenes"}
        builtin: {type: boolean}
        triangles: {$ref: '#/components/schemas/UInt64'}
        bounds: {$ref: '#/components/schemas/Bounds'}
        effects: {type: array, items: {$ref: '#/components/schemas/Effect'}}
        materials: {type: integer, format: int64, minimum: 0}
        lights: {type: integer, format: int64, minimum: 0}
        cameras: {type: integer, format: int64, minimum: 0}
        textures: {type: integer, format: int64, minimum: 0}
        sizeBytes: {$ref: '#/components/schemas/UInt64'}
        warnings: {type: array, items: {type: string}, description: "what the loader repaired or ignored (missing, undecodable or oversized textures), and an archive's files that were not stored"}
        createdAt: {type: string, format: date-time}
    ListScenesResponse:
      type: object
      properties:
        scenes: {type: array, items: {$ref: '#/components/schemas/Scene'}}

    CameraPose:
      type: object
      properties:
        eye: {$ref: '#/components/schemas/Vec3'}
        target: {$ref: '#/components/schemas/Vec3'}
        up: {$ref: '#/components/schemas/Vec3'}
        fovYDegrees: {type: number, format: double, exclusiveMinimum: true, minimum: 0, exclusiveMaximum: true,
                      maximum: 180}
    Camera:
      type: object
      description: one of index (a camera of the scene) or pose; unset, the scene's first camera or a framing one
      properties:
        index: {type: integer, format: int32, minimum: 0}
        pose: {$ref: '#/components/schemas/CameraPose'}
    Environment:
      type: object
      properties:
        radiance: {$ref: '#/components/schemas/Vec3'}
    RenderJob:
      type: object
      additionalProperties: false
      required: [sceneId]
      properties:
        sceneId: {type: string}
        width: {type: integer, format: int32, minimum: 1, maximum: 8192, default: 512}
        height: {type: integer, format: int32, minimum: 1, maximum: 8192, default: 512}
        spp: {type: integer, format: int32, minimum: 1, maximum: 65536, default: 16}
        bounces: {type: integer, format: int32, minimum: 0, maximum: 32, default: 4}
        method: {type: string, enum: [afra, ours, embree], default: ours}
        seed:
          oneOf:
            - {$ref: '#/components/schemas/UInt64'}
            - {type: integer, minimum: 0}
          default: '1'
        threads: {type: integer, format: int32, minimum: 0, default: 0, description: 0 is the server's threads per job}
        camera: {$ref: '#/components/schemas/Camera'}
        environment: {$ref: '#/components/schemas/Environment'}
        aovs: {type: boolean, default: false}
        clientToken: {type: string, maxLength: 128}

    JobState:
      type: string
      description: |
        QUEUED -> RUNNING -> SUCCEEDED or FAILED. Cancelling makes a QUEUED job CANCELLED at once and a RUNNING one
        CANCELLING, then CANCELLED once its render has stopped. SUCCEEDED, FAILED and CANCELLED are final;
        CANCELLING is not (its outputs are not ready, as for a running job). A restart queues QUEUED and RUNNING
        jobs again and makes CANCELLING ones CANCELLED.
      enum: [JOB_STATE_UNSPECIFIED, JOB_STATE_QUEUED, JOB_STATE_RUNNING, JOB_STATE_SUCCEEDED, JOB_STATE_FAILED,
             JOB_STATE_CANCELLED, JOB_STATE_CANCELLING]
    StateChange:
      type: object
      properties:
        state: {$ref: '#/components/schemas/JobState'}
        reason: {type: string}
        at: {type: string, format: date-time}
    JobProgress:
      type: object
      properties:
        fraction: {type: number, format: double, minimum: 0, maximum: 1}
        phase: {type: string, enum: [queued, load, build, trace, shade, write, done]}
        bounce: {type: integer, format: int32}
    Timings:
      type: object
      properties:
        queuedMs: {type: number, format: double}
        loadMs: {type: number, format: double}
        renderMs: {type: number, format: double}
        buildMs: {type: number, format: double}
        traceMs: {type: number, format: double}
        shadeMs: {type: number, format: double}
        writeMs: {type: number, format: double}
    Statistics:
      type: object
      properties:
        rays: {$ref: '#/components/schemas/UInt64'}
        raysPerSecond: {type: number, format: double}
        peakRssBytes: {$ref: '#/components/schemas/UInt64'}
        nonfinitePixels: {$ref: '#/components/schemas/UInt64'}
        maxDepth: {type: integer, format: int32}
        waves: {$ref: '#/components/schemas/UInt64'}
        effects: {type: array, items: {$ref: '#/components/schemas/Effect'}}
        reportJson: {type: string}
    Job:
      type: object
      properties:
        id: {type: string}
        spec: {$ref: '#/components/schemas/RenderJob'}
        state: {$ref: '#/components/schemas/JobState'}
        progress: {$ref: '#/components/schemas/JobProgress'}
        history: {type: array, items: {$ref: '#/components/schemas/StateChange'}}
        error: {type: string}
        timings: {$ref: '#/components/schemas/Timings'}
        statistics: {$ref: '#/components/schemas/Statistics'}
        createdAt: {type: string, format: date-time}
        attempts: {type: integer, format: int64, minimum: 0}
    ListJobsResponse:
      type: object
      properties:
        jobs: {type: array, items: {$ref: '#/components/schemas/Job'}}

    MethodParameter:
      type: object
      properties:
        name: {type: string}
        type: {type: string}
        defaultValue: {type: string}
        minimum: {type: string}
        maximum: {type: string}
        description: {type: string}
    Method:
      type: object
      properties:
        name: {type: string}
        description: {type: string}
        paper: {type: string}
        parameters: {type: array, items: {$ref: '#/components/schemas/MethodParameter'}}
    ListMethodsResponse:
      type: object
      properties:
        methods: {type: array, items: {$ref: '#/components/schemas/Method'}}
