openapi: 3.1.0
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
    GET /healthz needs "Authorization: Bearer <token>". A method a path does not take is 405 with Allow; on
    /healthz that holds for any method (QUERY, TRACE, ...) with or without a token. No field of any body is
    nullable: null is refused (400); leave a field out for its default.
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
          links:
            getScene: {$ref: '#/components/links/GetScene'}
            deleteScene: {$ref: '#/components/links/DeleteScene'}
            submitJobOfScene: {$ref: '#/components/links/SubmitJobOfScene'}
        '200':
          description: the same content was already stored
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
          links:
            getScene: {$ref: '#/components/links/GetScene'}
            deleteScene: {$ref: '#/components/links/DeleteScene'}
            submitJobOfScene: {$ref: '#/components/links/SubmitJobOfScene'}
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
          description: |
            the same key returns the same job (like the clientToken field, whose place it takes); printable
            ASCII; when clientToken is given too, both must be equal (400 otherwise). An empty value is no key
            (the server, as many do, drops header fields without a value)
          schema: {type: string, maxLength: 128, pattern: '^[ -~]*$'}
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
          links:
            getJob: {$ref: '#/components/links/GetJob'}
            watchJob: {$ref: '#/components/links/WatchJob'}
            cancelJob: {$ref: '#/components/links/CancelJob'}
            requeueJob: {$ref: '#/components/links/RequeueJob'}
            deleteJob: {$ref: '#/components/links/DeleteJob'}
            getJobImage: {$ref: '#/components/links/GetJobImage'}
            getJobStatistics: {$ref: '#/components/links/GetJobStatistics'}
            getJobPreview: {$ref: '#/components/links/GetJobPreview'}
        '200':
          description: an idempotent repeat; the existing job as it is now
          headers:
            Location: {$ref: '#/components/headers/Location'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
          links:
            getJob: {$ref: '#/components/links/GetJob'}
            watchJob: {$ref: '#/components/links/WatchJob'}
            cancelJob: {$ref: '#/components/links/CancelJob'}
            requeueJob: {$ref: '#/components/links/RequeueJob'}
            deleteJob: {$ref: '#/components/links/DeleteJob'}
            getJobImage: {$ref: '#/components/links/GetJobImage'}
            getJobStatistics: {$ref: '#/components/links/GetJobStatistics'}
            getJobPreview: {$ref: '#/components/links/GetJobPreview'}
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
      summary: Jobs, newest first, in pages
      description: |
        Newest first by (createdAt, id), in pages as Google's AIP-158 has them: a page's nextPageToken, passed
        as pageToken, continues just after that page's last job, so jobs submitted between two calls never shift
        the pages (every job that exists throughout is listed exactly once); nextPageToken is empty on the last
        page. The filters (state, name, label) combine with AND; keep them the same from page to page.
      parameters:
        - name: state
          in: query
          required: false
          description: only jobs in this state; the enum name or its short form (queued, running, ...)
          schema:
            type: string
            enum: [JOB_STATE_QUEUED, JOB_STATE_RUNNING, JOB_STATE_CANCELLING, JOB_STATE_SUCCEEDED, JOB_STATE_FAILED,
                   JOB_STATE_CANCELLED, queued, running, cancelling, succeeded, failed, cancelled]
        - name: name
          in: query
          required: false
          description: only jobs of this name (exactly)
          schema: {type: string, maxLength: 128, pattern: '^[ -~]*$'}
        - name: label
          in: query
          required: false
          description: |
            key=value: only jobs that have this label with this value; repeat it for more labels (all must match;
            at most 16; keys and values as a job's labels). One key with two values matches no job.
          style: form
          explode: true
          schema:
            type: array
            maxItems: 16
            items: {type: string, pattern: '^[a-z][a-z0-9_-]{0,62}=[ -~]{0,63}$'}
        - name: pageSize
          in: query
          required: false
          description: jobs per page; 0 (the default) is 50
          schema: {type: integer, minimum: 0, maximum: 1000, default: 0}
        - name: pageToken
          in: query
          required: false
          description: the nextPageToken of the previous page, as it was given (400 naming pageToken otherwise)
          schema: {type: string, pattern: '^([0-9a-f]{2})*$', maxLength: 256}
        - name: limit
          in: query
          required: false
          deprecated: true
          description: pageSize's former name (for one release), used when pageSize is not given (or 0)
          schema: {type: integer, minimum: 0, maximum: 1000}
      responses:
        '200':
          description: one page of the jobs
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
      operationId: deleteJob
      summary: Remove a finished job and its files
      description: |
        A succeeded, failed or cancelled job is removed with its record and its output files (204); its
        clientToken may then be used again. A job that is queued, running or cancelling is refused (409,
        failed_precondition) and left as it is: cancel it first with POST /v1/jobs/{id}:cancel.
      responses:
        '204': {description: removed}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}:cancel:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      operationId: cancelJob
      summary: Cancel a queued or running job (no request body)
      description: |
        Answers at once, without waiting for a render. A queued job is returned CANCELLED. A running job is
        returned CANCELLING: the request is recorded (on disk, in its history as "cancel requested by the client")
        and its render is being stopped; poll GET /v1/jobs/{id} or watch /v1/jobs/{id}/events for CANCELLED, which
        follows once the render has stopped and its partial files are removed (a running job never succeeds after
        this). A job that is already CANCELLING is returned unchanged. 409 (conflict) once the job has succeeded,
        failed or been cancelled.
      responses:
        '200':
          description: the job after the request (CANCELLED when it was queued, CANCELLING when it was running)
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}:requeue:
    parameters:
      - $ref: '#/components/parameters/JobId'
    post:
      operationId: requeueJob
      summary: Queue a failed or cancelled job again (no request body)
      description: |
        The job becomes QUEUED again ("requeued by the client" in its history, which is kept; error, timings and
        statistics cleared; its old output files removed) and runs as a new submission would, at its priority. A
        frame job keeps its finished frames (finishedFrames) and goes on from the first unfinished one.
        409 (failed_precondition) for a job that is queued, running, cancelling or succeeded; 404 when its scene
        was deleted meanwhile; 429 when the queue is full.
      responses:
        '200':
          description: the job, queued
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Job'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/Conflict'}
        '429': {$ref: '#/components/responses/TooManyRequests'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/image.exr:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: getJobImage
      summary: The rendered OpenEXR (32-bit float RGBA, AOV layers when asked for, dacrt/* metadata)
      description: >-
        For a frame job (RenderJob.frames), once it has succeeded: its last frame's EXR (every frame has its own
        at /v1/jobs/{id}/frames/{frame}/image.exr).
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
      description: For a frame job, once it has succeeded, its last frame's report.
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
      summary: An 8-bit sRGB PNG of the image through a view transform
      description: >-
        Without parameters, the preview the job wrote: the standard view transform (clamped, so radiance 1 is
        white) at exposure 0. With view, exposure or layer, made again from the job's EXR. For a frame job that
        has succeeded: an animated GIF of every frame at the range's fps (Content-Type image/gif); with view,
        exposure or layer a PNG of its last frame.
      parameters:
        - name: view
          in: query
          required: false
          schema: {type: string, enum: [standard, filmic, reinhard]}
          description: standard (clamped), filmic (ACES, Narkowicz's fit) or reinhard (x / (1 + x))
        - name: exposure
          in: query
          required: false
          schema: {type: number, minimum: -64, maximum: 64}
          description: stops the image is brightened by before the view transform
        - name: layer
          in: query
          required: false
          schema: {type: string, enum: [color, albedo, normal, depth]}
          description: >-
            color (the image), or an AOV layer of a job rendered with aovs true (400 naming layer otherwise):
            albedo, normal ((n + 1) / 2) or depth (1 - 0.9 z / the farthest hit; no hit is black)
      responses:
        '200':
          description: the preview
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            image/png:
              schema: {type: string, format: binary}
            image/gif:
              schema: {type: string, format: binary}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        '409': {$ref: '#/components/responses/NotReady'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/frames/{frame}/image.exr:
    parameters:
      - $ref: '#/components/parameters/JobId'
      - $ref: '#/components/parameters/FrameNumber'
    get:
      operationId: getFrameImage
      summary: A finished frame's OpenEXR, with dacrt/frame, dacrt/animationTime and dacrt/animation
      description: >-
        Served in any state of the job once the frame is finished (Job.finishedFrames), also while the job runs
        and after it was cancelled or failed; 404 naming the frame for a frame the job does not have or has not
        finished, and for a job without frames.
      responses:
        '200':
          description: the file, as dacrt-render --frames writes it for the same frame
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            image/x-exr:
              schema: {type: string, format: binary}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/frames/{frame}/stats.json:
    parameters:
      - $ref: '#/components/parameters/JobId'
      - $ref: '#/components/parameters/FrameNumber'
    get:
      operationId: getFrameStatistics
      summary: A finished frame's statistics report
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
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/frames/{frame}/preview.png:
    parameters:
      - $ref: '#/components/parameters/JobId'
      - $ref: '#/components/parameters/FrameNumber'
    get:
      operationId: getFramePreview
      summary: A finished frame's PNG preview (view, exposure and layer as for the job's preview)
      parameters:
        - name: view
          in: query
          required: false
          schema: {type: string, enum: [standard, filmic, reinhard]}
        - name: exposure
          in: query
          required: false
          schema: {type: number, minimum: -64, maximum: 64}
        - name: layer
          in: query
          required: false
          schema: {type: string, enum: [color, albedo, normal, depth]}
      responses:
        '200':
          description: the preview
          headers:
            Content-Length: {$ref: '#/components/headers/ContentLength'}
          content:
            image/png:
              schema: {type: string, format: binary}
        '400': {$ref: '#/components/responses/BadRequest'}
        '401': {$ref: '#/components/responses/Unauthorized'}
        '404': {$ref: '#/components/responses/NotFound'}
        default: {$ref: '#/components/responses/Error'}

  /v1/jobs/{id}/events:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      operationId: watchJob
      summary: Server-sent events of the job's changes
      description: |
        The stream starts with "retry: 2000" (a client that loses the stream reconnects after 2 s, as the
        EventSource standard has it), then one event now and one after every change of state or progress ("id:
        <version>", "event: job", "data: <the Job as one line of JSON>"); changes faster than the client reads
        are merged into the newest. The
        stream ends after an event with a final state (succeeded, failed, cancelled; not cancelling, which is
        followed by cancelled). An idle stream gets a comment line (": keep-alive") every 15 s. 429 when too many
        streams are open.
      responses:
        '200':
          description: the event stream
          content:
            text/event-stream:
              schema:
                description: one event's fields; data is the Job as one line of JSON
                type: object
                required: [event, id, data]
                properties:
                  event: {type: string, enum: [job]}
                  id: {type: string, pattern: '^[0-9]+$'}
                  data: {type: string}
                  retry: {type: integer, enum: [2000]}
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
    FrameNumber:
      name: frame
      in: path
      required: true
      description: a frame number of a frame job's range (RenderJob.frames)
      schema: {type: integer, minimum: 0, maximum: 999999999}

  # What a stateful client (or fuzzer) may call next with the id of a scene or job it got back.
  links:
    GetScene: {operationId: getScene, parameters: {id: '$response.body#/id'}}
    DeleteScene: {operationId: deleteScene, parameters: {id: '$response.body#/id'}}
    SubmitJobOfScene: {operationId: submitJob, requestBody: {sceneId: '$response.body#/id', width: 8, height: 8, spp: 1}}
    GetJob: {operationId: getJob, parameters: {id: '$response.body#/id'}}
    WatchJob: {operationId: watchJob, parameters: {id: '$response.body#/id'}}
    CancelJob: {operationId: cancelJob, parameters: {id: '$response.body#/id'}}
    RequeueJob: {operationId: requeueJob, parameters: {id: '$response.body#/id'}}
    DeleteJob: {operationId: deleteJob, parameters: {id: '$response.body#/id'}}
    GetJobImage: {operationId: getJobImage, parameters: {id: '$response.body#/id'}}
    GetJobStatistics: {operationId: getJobStatistics, parameters: {id: '$response.body#/id'}}
    GetJobPreview: {operationId: getJobPreview, parameters: {id: '$response.body#/id'}}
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
      description: |
        the request conflicts with the stored state: code conflict (a reused idempotency key, a scene in use, a
        cancel of a finished job) or failed_precondition (the job is not in a state the action needs: requeue of
        a job that is not failed or cancelled)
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
                     failed_precondition, payload_too_large, unsupported_media_type, resource_exhausted,
                     unavailable, internal]
            message: {type: string, example: 'width: 0 is outside 1..8192'}
            field:
              type: string
              description: the request field's JSON path (width, sceneId, camera.pose.eye.x), "" when none
      example: {error: {code: invalid_argument, message: 'width: 0 is outside 1..8192', field: width}}

    UInt64:
      type: string
      # 0 .. 18446744073709551615 in decimal, without leading zeros
      pattern: '^(0|[1-9][0-9]{0,18}|1[0-7][0-9]{18}|18[0-3][0-9]{17}|184[0-3][0-9]{16}|1844[0-5][0-9]{15}|18446[0-6][0-9]{14}|184467[0-3][0-9]{13}|1844674[0-3][0-9]{12}|184467440[0-6][0-9]{10}|1844674407[0-2][0-9]{9}|18446744073[0-6][0-9]{8}|1844674407370[0-8][0-9]{6}|18446744073709[0-4][0-9]{5}|184467440737095[0-4][0-9]{4}|18446744073709550[0-9]{3}|18446744073709551[0-5][0-9]{2}|1844674407370955160[0-9]{1}|1844674407370955161[0-4]|18446744073709551615)$'
      description: a 64-bit unsigned integer in decimal (a string on output; a string or a number on input)

    Vec3:
      type: object
      additionalProperties: false
      description: a point or direction; each coordinate finite as a 32-bit float (what the renderer uses)
      properties:
        x: {type: number, format: double, minimum: -3.4028234663852886e+38, maximum: 3.4028234663852886e+38}
        y: {type: number, format: double, minimum: -3.4028234663852886e+38, maximum: 3.4028234663852886e+38}
        z: {type: number, format: double, minimum: -3.4028234663852886e+38, maximum: 3.4028234663852886e+38}
    Radiance:
      type: object
      additionalProperties: false
      description: linear RGB radiance, each component in [0, 1e6]
      properties:
        x: {type: number, format: double, minimum: 0, maximum: 1000000}
        y: {type: number, format: double, minimum: 0, maximum: 1000000}
        z: {type: number, format: double, minimum: 0, maximum: 1000000}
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
      additionalProperties: false
      description: |
        eye and target must differ (the camera looks from eye to target; 400 naming camera.pose.target
        otherwise), and up must be neither zero nor parallel to target - eye (400 naming camera.pose.up)
      properties:
        eye: {$ref: '#/components/schemas/Vec3'}
        target: {$ref: '#/components/schemas/Vec3'}
        up: {$ref: '#/components/schemas/Vec3'}
        fovYDegrees:
          type: number
          format: double
          description: vertical field of view in degrees, in [0.001, 179.99]; 0 (or absent) is the default, 45
          anyOf:
            - enum: [0]
            - {minimum: 0.001, maximum: 179.99}
    Camera:
      type: object
      additionalProperties: false
      description: |
        one of index (a camera of the scene) or pose, never both (400 "camera: give index or pose, not both");
        neither (an empty object, or no camera at all): the scene's first camera, or a framing of its bounds
      properties:
        index: {type: integer, format: int32, minimum: 0}
        pose: {$ref: '#/components/schemas/CameraPose'}
      oneOf:
        - {required: [index]}
        - {required: [pose]}
        - {maxProperties: 0}
    Environment:
      type: object
      additionalProperties: false
      not:
        required: [radiance, auto]
        properties: {auto: {enum: [true]}}
      properties:
        radiance: {$ref: '#/components/schemas/Radiance'}
        auto:
          type: boolean
          description: >-
            true: where nothing in the scene emits light, a constant white sky of radiance 1 (the Job's warnings
            say so); elsewhere nothing. Refused (400) together with a radiance (even a zero one).
    RenderJob:
      type: object
      additionalProperties: false
      required: [sceneId]
      properties:
        sceneId:
          type: string
          description: an uploaded scene's id (64 lowercase hex digits) or the built-in cornell
          pattern: '^([0-9a-f]{64}|cornell)$'
        width: {type: integer, format: int32, minimum: 1, maximum: 8192, default: 512}
        height: {type: integer, format: int32, minimum: 1, maximum: 8192, default: 512}
        spp: {type: integer, format: int32, minimum: 1, maximum: 65536, default: 16}
        bounces: {type: integer, format: int32, minimum: 0, maximum: 32, default: 4,
                  description: 'left out: 4, or the --max-bounces of the server when that is lower'}
        method: {type: string, enum: [afra, ours, embree], default: ours}
        seed:
          oneOf:
            - {$ref: '#/components/schemas/UInt64'}
            - {type: integer, minimum: 0, maximum: 18446744073709551615}
          default: '1'
        threads:
          type: integer
          format: int32
          minimum: 0
          default: 0
          description: >-
            0 is the server's threads per job; at most the server's hardware threads (GET /v1/methods says how
            many; 400 above)
        camera: {$ref: '#/components/schemas/Camera'}
        environment: {$ref: '#/components/schemas/Environment'}
        aovs: {type: boolean, default: false}
        clientToken:
          type: string
          maxLength: 128
          pattern: '^[ -~]*$'
          description: printable ASCII; equal to the Idempotency-Key header when both are given
        name: {type: string, maxLength: 128, pattern: '^[ -~]*$', description: what the client calls the job}
        labels:
          type: object
          description: |
            labels to find jobs by (GET /v1/jobs?label=key=value), as Kubernetes and Google Cloud have them: keys
            match ^[a-z][a-z0-9_-]{0,62}$ (400 naming labels otherwise)
          maxProperties: 16
          propertyNames: {pattern: '^[a-z][a-z0-9_-]{0,62}$'}
          additionalProperties: {type: string, maxLength: 63, pattern: '^[ -~]*$'}
        priority:
          type: integer
          format: int32
          minimum: -100
          maximum: 100
          default: 0
          description: higher runs first; jobs of one priority run in the order they were queued
        referenceJobId:
          type: string
          pattern: '^([0-9a-f]{32})?$'
          description: >-
            a succeeded job of the same width and height: once rendered, this job's image is compared with its
            image and statistics.vsReference (and stats.json's "reference") get the RMSE, relative MSE and PSNR,
            as dacrt-render --reference computes them; 400 naming referenceJobId when the job does not exist, has
            not succeeded or has another size. Empty: none. Not with frames
        frames: {$ref: '#/components/schemas/FrameRange'}
    FrameRange:
      type: object
      additionalProperties: false
      description: |
        A sequence of the scene's animation instead of one image, as dacrt-render --frames A-B:STEP --fps F
        --animation X: frames start, start + step, ... up to end, frame n posed at n / fps seconds. Each frame
        is rendered with the job's settings and written as its own EXR (dacrt/frame, dacrt/animationTime,
        dacrt/animation), preview and statistics, served at /v1/jobs/{id}/frames/{frame}/. A restart, or a
        requeue of a failed or cancelled job, resumes from the first unfinished frame (finished frames are never
        rendered again). 400 naming the field for a negative start, an inverted range, a step below 1, an fps
        outside (0, 1000], more than 10000 frames, an end past the animation's end at fps (frames.end), an
        animation the scene does not have (frames.animation, listing its animations), and a scene without
        animations (frames).
      properties:
        start: {type: integer, format: int32, minimum: 0, default: 0}
        end: {type: integer, format: int32, minimum: 0, default: 0, description: the last frame (inclusive)}
        step: {type: integer, format: int32, minimum: 1, default: 1}
        fps: {type: number, format: double, exclusiveMinimum: 0, maximum: 1000, default: 24}
        animation:
          type: string
          maxLength: 128
          pattern: '^[ -~]*$'
          description: the animation's name or index; empty the scene's first
    FinishedFrame:
      type: object
      description: a frame of a frame job whose files are on disk (durably); a restart never renders it again
      properties:
        frame: {type: integer, format: int32}
        attempt: {type: integer, format: int64, minimum: 0, description: the job's attempt that rendered it}
        finishedAt: {type: string, format: date-time}
        renderMs: {type: number, format: double}
        animationTime: {type: number, format: double, description: seconds into the animation (frame / fps)}

    JobState:
      type: string
      description: |
        QUEUED -> RUNNING -> SUCCEEDED or FAILED. Cancelling makes a QUEUED job CANCELLED at once and a RUNNING one
        CANCELLING, then CANCELLED once its render has stopped. SUCCEEDED, FAILED and CANCELLED are final;
        CANCELLING is not (its outputs are not ready, as for a running job). POST :requeue makes a FAILED or
        CANCELLED job QUEUED again; DELETE removes a finished one. A restart queues QUEUED and RUNNING jobs again
        (by priority, then in the order they were queued) and makes CANCELLING ones CANCELLED.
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
        etaSeconds:
          type: number
          format: double
          minimum: 0
          description: seconds left by the renderer's estimate; absent until it has timed a first phase, 0 when done
        framesDone:
          type: integer
          format: int32
          description: a frame job's finished frames (in this and earlier runs); fraction is over the whole sequence
        framesTotal: {type: integer, format: int32, description: a frame job's frame count}
        frame: {type: integer, format: int32, description: the frame rendering now (absent between frames)}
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
        reportJson:
          type: string
          description: never sent over HTTP (GET /v1/jobs/{id}/stats.json serves the report); only gRPC's GetStatistics sets it
        vsReference: {$ref: '#/components/schemas/ImageDifference'}
    ImageDifference:
      type: object
      description: the error of the job's image against its referenceJobId's over RGB
      properties:
        jobId: {type: string, description: the reference job}
        rmse: {type: number, format: double}
        relativeMse: {type: number, format: double, description: "mean of (x - r)^2 / (r^2 + 0.01)"}
        psnrDb:
          description: PSNR in dB with peak 1; "Infinity" for identical images
          oneOf:
            - {type: number, format: double}
            - {type: string, enum: [Infinity]}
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
        queuedAt:
          type: string
          format: date-time
          description: when it last entered the queue (its submission, or a requeue)
        warnings:
          type: array
          items: {type: string}
          description: >-
            what the user should know about the image: that it is black because nothing in the scene emits
            light and the environment is black, or that environment.auto lit it
        finishedFrames:
          type: array
          items: {$ref: '#/components/schemas/FinishedFrame'}
          description: a frame job's finished frames, in frame order
    ListJobsResponse:
      type: object
      properties:
        jobs: {type: array, items: {$ref: '#/components/schemas/Job'}}
        nextPageToken: {type: string, description: 'pass as pageToken for the next page; empty on the last page'}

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
