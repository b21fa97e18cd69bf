openapi: 3.1.0
jsonSchemaDialect: https://spec.openapis.org/oas/3.1/dialect/base
info:
  title: Hexaglide design service
  version: 0.1.0
  summary: Kinematics, motions, workspace maps, tolerance studies, candidate evaluations, geometry optimizations and recording diagnoses for a Hexaglide parallel platform.
  description: |
    HTTP shell over the hexaglide library (`hexaglide serve`). Nothing numeric lives in the
    service: every route is a plain call into the same functions the CLI uses.

    **Units and frames.** Units are in every field name: `_mm` millimetres, `_deg` degrees,
    `_arcmin` arc minutes, `_mm2` square millimetres. The base frame B is fixed with z up; the
    platform frame P moves. A pose is the platform origin in B (`position_mm`) and the rotation
    R_BP = Rz(rz)·Ry(ry)·Rx(rx) given as extrinsic x-y-z Euler angles `rotation_deg` = [rx, ry, rz].
    Joint travels `q_mm` are six numbers, leg 0 first. JSON has no infinity or NaN: where a
    value can be infinite or undefined (a singular Jacobian) the service writes `null`.

    **Request bodies.** Every POST takes `application/json` (a `; charset=...` suffix is
    accepted; the media type itself is compared exactly, in lower case). Request objects reject
    unknown fields (`additionalProperties: false` below) so that a typo is never ignored.
    Documents nested deeper than 64 levels are refused as malformed.

    **Errors** are RFC 9457 problem details (`application/problem+json`, schema `Problem`).
    Input that parses as JSON but is refused (missing or unknown field, wrong type, value out of
    range, unit axis not of length 1, unreachable home pose, ...) is 422 with `errors`:
    `[{pointer, value, reason}]` (schema `InvalidInputProblem`), `pointer` being the RFC 6901
    JSON pointer of the field in the submitted document. Text that is not JSON, or a number that
    overflows a double (`1e400`), is 400 with the same `errors` form.

    **Refusals before routing.** Before any route is looked up, and for every method and path
    (docs/security.md has the limits and the reasons):
    - a request with a `Transfer-Encoding` header (chunked bodies) is refused with **400**
      ("Transfer-Encoding not accepted"): send a `Content-Length` instead;
    - a request with a `Content-Encoding` header (compressed bodies) is refused with **415**
      ("Content-Encoding not accepted");
    - a POST, PUT or PATCH without `Content-Length` is refused with **411** ("Length required");
    - a `Content-Length` that is not a decimal number, or given more than once, is refused with **400**;
    - a `Content-Length` above the payload limit (8 MiB = 8388608 bytes by default) is refused with
      **413** ("Payload too large") and `Connection: close`, before the body is read;
    - more than 100 header fields, or more than 16384 bytes of request line and headers, is **431**;
    - a request target that is not valid UTF-8 once percent-decoded (`/%ff`), or a header value
      that is not valid UTF-8, is **400** naming the target or the header;
    - a request whose line, headers and body have not all arrived within 10 s of its first byte
      is **408** (a deadline for the whole request, not per read);
    - when one client address has more than 64 requests still arriving, its oldest ones that
      have been arriving for more than a second are answered **429** and closed;
    - a `Host` header that is not one of the server's allowed hosts is **400** (default on a
      loopback address: localhost, 127.0.0.1, ::1; `--allowed-hosts` changes it);
    - without a valid API token, when the server has tokens, every `/api/` path but
      `/api/v1/health` is **401** with `WWW-Authenticate: Bearer`.

    **Access.** API tokens (`Authorization: Bearer <token>`, security scheme `apiToken`) are
    required whenever the server has any (`--token-file`, `HEXAGLIDE_API_TOKEN_FILE`,
    `HEXAGLIDE_API_TOKEN`), and a server that binds a non-loopback address refuses to start
    without one; on loopback without tokens they are not needed. Each token is a caller: a job
    belongs to the caller that submitted it, lists show only the caller's jobs, and another
    caller's job id is 404. Job ids are 128 random bits.

    **Results** are kept compressed and streamed back. A job whose result would exceed the
    server's result limit (64 MiB by default) is refused at POST with 422, whatever its kind
    (studies, evaluations, maps, optimizations, diagnoses, checks): the error names the field
    the size grows with and gives the computed size. Parsing and synchronous work stop when the client disconnects or after 60 s (503).

    A path that is not listed here, or a listed path with a method not listed for it, is 404
    (problem+json; the server does not answer 405), except that the static web page is served
    under / when the server has a web directory. HEAD is answered like GET; OPTIONS is 404.
    A request URI longer than 8192 bytes is 414.
    Every response carries `X-Content-Type-Options: nosniff` and `Cache-Control: no-store`.

    **Jobs.** Studies, evaluations, maps, optimizations and diagnoses can take minutes, so POST answers
    202 with a `Location` of the job; poll it with GET until `state` is `succeeded`, `failed`,
    `cancelled` or `interrupted`. Jobs are durable (SQLite in the data directory): finished
    results survive a restart; jobs that were queued or running when the server stopped are
    `interrupted` and keep their request, so they can be resubmitted. At most 16 jobs wait in the queue by default;
    beyond that POST answers 503 with `Retry-After`.
servers:
  - url: /
    description: The server that serves this document.
security:
  - apiToken: []
  - {}
tags:
  - name: service
    description: Health, version and this document.
  - name: geometry
    description: Preset geometries and validation of user geometries.
  - name: kinematics
    description: Batched inverse and forward kinematics.
  - name: motions
    description: Single moves and spiral searches with their deviation from the ideal path, answered at once.
  - name: maps
    description: Path-deviation and conditioning maps over a workspace, run as jobs.
  - name: studies
    description: Monte Carlo tolerance studies with first-order bounds, run as jobs.
  - name: evaluations
    description: Several candidate geometries studied and ranked, run as a job.
  - name: optimizations
    description: Geometry optimizations (NLopt) of the worst-case pose error under the tolerances, run as jobs.
  - name: diagnoses
    description: A machine's recording compared with the simulation (located residuals, geometric calibration, missing physics named), run as jobs.
  - name: commissioning
    description: Calibration plans, instrument registration and controller compensation
  - name: checks
    description: Candidate geometries checked against an accuracy budget (pass/fail per named limit, for CI), run as jobs.
paths:
  /api/v1/health:
    get:
      tags: [service]
      operationId: getHealth
      summary: Liveness and job queue occupancy
      description: Always 200 while the server is serving; reports how many jobs wait in the queue. Needs no token (probes).
      security: []
      responses:
        '200':
          description: The server is up.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
              example:
                status: ok
                queued_jobs: 0
                max_queued_jobs: 16
        '400':
          $ref: '#/components/responses/Refused'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/version:
    get:
      tags: [service]
      operationId: getVersion
      summary: Library and API version
      description: The library version (the CMake project version) and the API version of the paths.
      responses:
        '200':
          description: The versions.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Version'
              example:
                library_version: 0.1.0
                api_version: v1
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/reference/paper-tables:
    get:
      tags: [service]
      operationId: getPaperTables
      summary: The seed paper's Tables 3-6
      description: |
        The published statistics (max, mean, s of the per-pose maximum |deviation|) for the four
        tolerance sources, with the tolerances, grid, samples and z reference the authors used,
        so that a client can show a study of the prototype beside them.
      responses:
        '200':
          description: The reference tables.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PaperTables'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/presets:
    get:
      tags: [geometry]
      operationId: listPresets
      summary: Names of the preset geometries
      description: Every name accepted as `preset` in a request, with a one-line description.
      responses:
        '200':
          description: The presets.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/PresetList'
              example:
                presets:
                  - name: paper-prototype
                    description: 'Polikarpov et al. 2025, Table 1: vertical ball screws, bar length 236.5 mm, home z 278.256 mm'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/presets/{name}:
    get:
      tags: [geometry]
      operationId: getPreset
      summary: One preset geometry
      description: The preset as a full geometry document (the form a request's `geometry` takes).
      parameters:
        - name: name
          in: path
          required: true
          description: A preset name from GET /api/v1/presets.
          schema:
            type: string
          example: paper-prototype
      responses:
        '200':
          description: The geometry.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Geometry'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/geometries/validate:
    post:
      tags: [geometry]
      operationId: validateGeometry
      summary: Validate a geometry and report its home pose
      description: |
        Reads and validates a geometry: finite numbers, unit axes (length 1 within 1e-6), positive
        bar lengths, strokes with min < max, no two coincident base anchors or platform joints
        (within 1e-6 mm), and a home pose that is reachable inside every stroke. Answers with the
        geometry as the service reads it (defaults filled in), the joint travels at home and the
        conditioning there. A geometry that fails is 422 naming the field.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/Geometry'
            examples:
              vertical-axes:
                summary: The paper prototype with a shorter name
                value:
                  name: prototype
                  ik_branch: platform_above_joints
                  home:
                    position_mm: [0, 0, 278.256]
                    rotation_deg: [0, 0, 0]
                  legs:
                    - {base_anchor_mm: [47.04, 104.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [20, 95, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    - {base_anchor_mm: [114.04, -11.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [92.272, -30.179, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    - {base_anchor_mm: [67, -93, 43.5], axis: [0, 0, 1], platform_joint_mm: [72.272, -64.821, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    - {base_anchor_mm: [-67, -93, 43.5], axis: [0, 0, 1], platform_joint_mm: [-72.272, -64.821, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    - {base_anchor_mm: [-114.04, -11.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [-92.272, -30.179, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    - {base_anchor_mm: [-47.04, 104.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [-20, 95, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
      responses:
        '200':
          description: The geometry is valid.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GeometryValidation'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/ik:
    post:
      tags: [kinematics]
      operationId: inverseKinematics
      summary: Batched inverse kinematics
      description: |
        For each pose, the joint travels q_mm in closed form on the geometry's IK branch. A pose
        that no bar can reach, or (with `check_stroke`) that needs a travel outside a stroke, is
        reported in its result as `reachable: false` with the first failing leg; the batch still
        answers 200. Results are in the order of `poses`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/IkRequest'
            examples:
              two-poses:
                summary: Home and a shifted, rotated pose on the preset
                value:
                  preset: paper-prototype
                  poses:
                    - position_mm: [0, 0, 278.256]
                    - position_mm: [10, -5, 275]
                      rotation_deg: [1, -0.5, 2]
                  check_stroke: true
                  include_conditioning: true
      responses:
        '200':
          description: One result per pose.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/IkResponse'
              example:
                results:
                  - reachable: true
                    q_mm: [-0.25600487, -0.25603326, -0.25604353, -0.25604353, -0.25603326, -0.25600487]
                  - reachable: false
                    failure:
                      kind: stroke_limit
                      leg: 0
                      message: leg 0 needs q = 221.744 mm, beyond the stroke limit 100 mm
                      q_mm: 221.74399512685514
                      limit_mm: 100.0
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/fk:
    post:
      tags: [kinematics]
      operationId: forwardKinematics
      summary: Batched forward kinematics
      description: |
        For each joint vector, Newton's method on the six bar-length residuals, started from
        `initial_pose` (default: the geometry's home). Each result says why the solver stopped
        (`status`) and its residual; the pose is given only when `status` is `converged`. The
        batch answers 200 whatever the statuses. Results are in the order of `joints_mm`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/FkRequest'
            examples:
              two-joint-vectors:
                summary: Two joint vectors on the preset, with conditioning
                value:
                  preset: paper-prototype
                  joints_mm:
                    - [0, 0, 0, 0, 0, 0]
                    - [1, 2, 3, 4, 5, 6]
                  max_iterations: 30
                  include_conditioning: true
      responses:
        '200':
          description: One result per joint vector.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/FkResponse'
              example:
                results:
                  - status: converged
                    iterations: 4
                    residual_mm: 8.526512829121202e-14
                    pose:
                      position_mm: [16.41003901196154, -0.002653837945266902, 281.1207305244495]
                      rotation_deg: [-0.20175036389311204, 0.2891455655650519, -2.814704816483083]
                  - status: singular
                    iterations: 27
                    residual_mm: 3893660505883.2246
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/openapi.yaml:
    get:
      tags: [service]
      operationId: getOpenApiDocument
      summary: This document
      description: |
        The HTTP contract as YAML. The route exists only when the server was started with the
        document installed beside it (`hexaglide serve` looks for api/openapi.yaml next to the
        executable); if the file disappears afterwards the route answers 404.
      responses:
        '200':
          description: The OpenAPI document.
          content:
            application/yaml:
              schema:
                type: string
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/studies:
    post:
      tags: [studies]
      operationId: createStudy
      summary: Start a tolerance study
      description: |
        Validates the request (422 naming the field) and queues a job that runs the Monte Carlo
        tolerance study over the workspace, then the first-order propagation. Answers 202 with
        the job's `Location`. Validation includes reachability: a workspace pose the nominal
        geometry cannot reach (or only beyond a stroke) is 422 at once, with pointer
        `/workspace/poses/<k>` for a pose list and `/workspace/grid` (value: the position) for a
        grid; so is a study of more than 1e9 FK solves (poses × samples, pointer
        `/samples_per_pose`). `input_hash` is the SHA-256 of the request as re-serialised by the server (keys
        sorted), so equal requests have equal hashes; with the same seed the result is identical
        whatever the thread count.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/StudyRequest'
            examples:
              grid:
                summary: examples/study-request.json (a 7 × 7 × 3 grid, 50 samples per pose)
                value:
                  preset: paper-prototype
                  tolerances:
                    bar_length_mm: 0.2
                    axis_position_mm: 0.1
                    axis_orientation_arcmin: 20
                    platform_joint_mm: 0.02
                  workspace:
                    grid:
                      x_mm: {min: -30, max: 30, step: 10}
                      y_mm: {min: -30, max: 30, step: 10}
                      z_mm: {min: 270, max: 285, step: 7.5}
                      rotation_deg: [0, 0, 1.0]
                  samples_per_pose: 50
                  seed: 7
                  z_reference: nominal
              pose-list:
                summary: examples/pose-list-study.json (two explicit poses)
                value:
                  preset: paper-prototype
                  tolerances:
                    bar_length_mm: 0.2
                  workspace:
                    poses:
                      - position_mm: [0, 0, 278.256]
                      - position_mm: [10, -5, 275]
                        rotation_deg: [1, -0.5, 2]
                  samples_per_pose: 200
                  seed: 3
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [studies]
      operationId: listStudies
      summary: The latest study jobs
      description: The 100 most recently created study jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/studies/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [studies]
      operationId: getStudy
      summary: A study job's state, progress and result
      description: |
        While queued or running: `progress`. When succeeded: `progress` (fraction 1, stage
        "done") and `result` (a StudyResult with `input_hash`). When failed: `error`. When
        interrupted: `detail`. Always: the submitted `request`.
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/StudyJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [studies]
      operationId: cancelStudy
      summary: Cancel a study job
      description: |
        A queued job is removed from the queue and is `cancelled` at once (200). A running job is
        asked to stop (202, state `cancelling`); it becomes `cancelled` when its current pose
        finishes. A job that has already ended is 409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/evaluations:
    post:
      tags: [evaluations]
      operationId: createEvaluation
      summary: Start an evaluation of candidate geometries
      description: |
        Validates the request (422 naming the field, e.g. `/candidates/2/geometry/legs/0/bar_length_mm`)
        and queues a job that, for each candidate in turn, checks reachability of the workspace,
        and if every pose is reachable computes the conditioning, the Monte Carlo study and the
        first-order bounds; the candidates are then ranked by the Monte Carlo maximum horizontal
        deviation. The study fields have the same meaning, defaults and limits as in a study
        request. Answers 202 with the job's `Location`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/EvaluationRequest'
            examples:
              preset-and-named:
                summary: The preset against itself under another name, on the paper's grid
                value:
                  candidates:
                    - preset: paper-prototype
                    - name: prototype again
                      preset: paper-prototype
                  tolerances:
                    bar_length_mm: 0.1
                    axis_orientation_arcmin: 10
                  workspace:
                    grid:
                      x_mm: {min: -30, max: 30, step: 5}
                      y_mm: {min: -30, max: 30, step: 5}
                      z_mm: {min: 278.256, max: 278.256}
                  samples_per_pose: 20
                  seed: 1
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [evaluations]
      operationId: listEvaluations
      summary: The latest evaluation jobs
      description: The 100 most recently created evaluation jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/evaluations/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [evaluations]
      operationId: getEvaluation
      summary: An evaluation job's state, progress and result
      description: |
        As for a study job. While running, `progress.best_so_far` names the best candidate
        evaluated so far (null until one has been evaluated).
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/EvaluationJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [evaluations]
      operationId: cancelEvaluation
      summary: Cancel an evaluation job
      description: |
        A queued job is `cancelled` at once (200); a running one is asked to stop (202, state
        `cancelling`); a job that has already ended is 409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/motions:
    post:
      tags: [motions]
      operationId: evaluateMove
      summary: Plan one move and measure how far it strays from the straight line
      description: |
        Plans one move from `start` (default: the geometry's home) to `goal`, answered at once.
        `space: joint` (default) blends the joint travels from IK(start) to IK(goal) and solves
        each sample's platform pose by FK (what a point-to-point controller does); `space: task`
        follows the straight segment and the rotation geodesic with the joints by IK (the
        `equal_velocity` blend is refused there, 422 at /blend). Every sample carries its
        deviation from the start–goal segment; when the move succeeds, `deviation` summarises
        the largest one. A move that cannot be carried out is still 200, with a `status` other
        than `ok`, the `reason`, the `failure` and the samples before it.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MotionRequest'
            examples:
              joint-move:
                summary: A 10-step joint-interpolated move 5 mm along x from home
                value:
                  preset: paper-prototype
                  goal:
                    position_mm: [5, 0, 278.256]
                  steps: 10
              task-line:
                summary: A 10-step straight line by IK to a shifted, rotated pose, smoothstep timing
                value:
                  preset: paper-prototype
                  start:
                    position_mm: [0, 0, 278.256]
                  goal:
                    position_mm: [10, -5, 275]
                    rotation_deg: [1, -0.5, 2]
                  space: task
                  blend: smoothstep
                  steps: 10
              unreachable-goal:
                summary: A goal no bar reaches (200 with status goal_unreachable)
                value:
                  preset: paper-prototype
                  goal:
                    position_mm: [500, 0, 278.256]
                  steps: 10
      responses:
        '200':
          description: The move, its samples and (when ok) its deviation.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MotionResult'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/motions/spirals:
    post:
      tags: [motions]
      operationId: spiralSearch
      summary: Run a rectangular spiral search as joint-space moves between its corners
      description: |
        The square spiral of a search (e.g. for a through-hole insertion) around `center`
        (default: home) in the plane z = center z, answered at once. With m = floor(max_radius_mm
        / step_mm) rings the spiral has 4m + 1 legs and 4m + 2 corners (the center first); leg k
        has length (floor(k/2) + 1)·step_mm, the last one 2m·step_mm, so the outer ring closes the
        square |u|, |v| ≤ m·step_mm of the spiral frame (B's x, y turned by `yaw_deg` about z).
        The platform keeps the center's rotation. IK of every corner comes first; then each leg
        runs as a joint-space move (as POST /api/v1/motions with `space: joint`) and its
        deviation is measured from its own ideal segment. At most 10000 legs and 1e6 samples
        (legs × (steps_per_leg + 1)), 422 at /max_radius_mm or /steps_per_leg. A spiral that
        cannot be completed is still 200, with the legs that ran and a `status` other than `ok`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/SpiralRequest'
            examples:
              two-rings:
                summary: Two rings of 1 mm around home (9 legs of 5 steps)
                value:
                  preset: paper-prototype
                  step_mm: 1
                  max_radius_mm: 2
                  steps_per_leg: 5
              clockwise-turned:
                summary: One clockwise ring starting along −y, the frame turned by 30°, smoothstep
                value:
                  preset: paper-prototype
                  center:
                    position_mm: [5, 5, 275]
                  step_mm: 1
                  max_radius_mm: 1
                  direction: cw
                  start_direction: '-y'
                  yaw_deg: 30
                  blend: smoothstep
                  steps_per_leg: 4
      responses:
        '200':
          description: The spiral, its legs and the largest deviation.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SpiralResult'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/maps:
    post:
      tags: [maps]
      operationId: createMap
      summary: Start a workspace map (path deviation or conditioning)
      description: |
        Validates the request (422 naming the field) and queues a job that computes, over the
        workspace's points:
        - `kind: deviation`: for every goal and blend, the joint-space move from `start`
          (default: home) to the goal and its largest deviation from the straight segment; at
          most 1e6 moves (goals × blends) and 1e8 FK solves (× steps), 422 at /workspace;
        - `kind: conditioning`: the local motion quality (condition number, manipulability, error
          amplification, nonlinearity, curvature) at every pose and the global conditioning
          index; the deviation-only fields are refused (422 at the field).
        Unreachable points (and an unreachable deviation start) are results, not request errors.
        Answers 202 with the job's `Location`. Maps are deterministic: `seed` is always 0, and the
        result does not depend on `threads`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/MapRequest'
            examples:
              conditioning-grid:
                summary: Conditioning over a 3 × 3 grid at the home elevation
                value:
                  preset: paper-prototype
                  kind: conditioning
                  workspace:
                    grid:
                      x_mm: {min: -10, max: 10, step: 10}
                      y_mm: {min: -10, max: 10, step: 10}
                      z_mm: {min: 278.256, max: 278.256}
              deviation-grid:
                summary: Deviation of 10-step moves from home to a 3 × 3 grid of goals, two blends
                value:
                  preset: paper-prototype
                  kind: deviation
                  workspace:
                    grid:
                      x_mm: {min: -10, max: 10, step: 10}
                      y_mm: {min: -10, max: 10, step: 10}
                      z_mm: {min: 278.256, max: 278.256}
                  blends: [linear, equal_velocity]
                  steps: 10
              deviation-pose-list:
                summary: Deviation to two explicit goals, one of them unreachable
                value:
                  preset: paper-prototype
                  kind: deviation
                  start:
                    position_mm: [0, 0, 278]
                  workspace:
                    poses:
                      - position_mm: [10, -5, 275]
                        rotation_deg: [1, -0.5, 2]
                      - position_mm: [500, 0, 278]
                  blends: [smoothstep]
                  steps: 10
                  threads: 1
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [maps]
      operationId: listMaps
      summary: The latest map jobs
      description: The 100 most recently created map jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/maps/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [maps]
      operationId: getMap
      summary: A map job's state, progress and result
      description: |
        As for a study job. When succeeded, `result` is a DeviationMapResult or a
        ConditioningMapResult (by the request's `kind`) with `input_hash`; a deviation map whose
        start is unreachable also succeeds, with status `start_unreachable` and no blends.
        While running, `progress.stage` reads "deviation map: point <done> of <total>" (or
        "conditioning map: ...").
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/MapJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [maps]
      operationId: cancelMap
      summary: Cancel a map job
      description: |
        A queued job is `cancelled` at once (200); a running one is asked to stop (202, state
        `cancelling`) and becomes `cancelled`, without a result, when its current chunk of
        points finishes; a job that has already ended is 409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/optimizations:
    post:
      tags: [optimizations]
      operationId: createOptimization
      summary: Start a geometry optimization
      description: |
        Validates the request (422 naming the field, e.g. `/design_space/variables/base_radius_mm/min`,
        `/constraints/footprint/max_radius_mm`, `/search/starts`) and queues a job that searches
        the design space (NLopt SLSQP or COBYLA, multi-start) for the geometry with the least
        worst-case pose error over the workspace under the tolerances, subject to the enabled
        constraints; then runs the Monte Carlo studies of the start and of the optimum and, when
        an optimum was found, the footprint trade-off sweep (`pareto`). Every field but the start
        geometry (exactly one of `preset` and `geometry`) is optional. Workspace positions are
        offsets from the home position. The workspace need not be reachable by the start
        geometry: that is a result (status `infeasible` or a design that is not `computable`),
        not a request error. Answers 202 with the job's `Location`; the job's `seed` is
        `search.seed`. With the same request and seed the result is identical whatever the
        thread count, unless `search.time_limit_s` stops the search (`wall_s` is never
        reproducible).
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/OptimizationRequest'
            examples:
              small-symmetric:
                summary: The preset's symmetric design space on a 3 × 3 grid, one start of 300 evaluations, no sweep
                value:
                  preset: paper-prototype
                  design_space:
                    parameterization: symmetric
                    variables:
                      bar_length_mm: {max_change: 60}
                      platform_half_angle_deg: {min: -30, max: 30}
                  tolerances:
                    bar_length_mm: 0.2
                    axis_position_mm: 0.1
                    axis_orientation_arcmin: 20
                  workspace:
                    grid:
                      x_mm: {min: -10, max: 10, step: 10}
                      y_mm: {min: -10, max: 10, step: 10}
                      z_mm: {min: 0, max: 0}
                  objective:
                    kind: first_order
                    horizontal_weight: 1
                  constraints:
                    ball_joint: {max_angle_deg: 30}
                    footprint: {max_radius_mm: 120}
                  search:
                    method: slsqp
                    starts: 1
                    max_evaluations: 300
                    seed: 1
                  study:
                    samples_per_pose: 20
                    seed: 1
                  pareto:
                    footprint_radii_mm: []
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [optimizations]
      operationId: listOptimizations
      summary: The latest optimization jobs
      description: The 100 most recently created optimization jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/optimizations/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [optimizations]
      operationId: getOptimization
      summary: An optimization job's state, progress and result
      description: |
        As for a study job. When succeeded, `result` is an OptimizationResult with `input_hash`
        (status `optimized`, or `infeasible` when no feasible design was found: that job still
        succeeds). While running, `progress.stage` reads "geometry search: <n> evaluations",
        `progress.fraction` is the share of `search.max_evaluations` spent (at most 0.99; the
        studies and the sweep come after), and `progress.best_so_far` is
        `{evaluations, best_objective_mm, feasible}`: the best feasible objective so far, or
        while none is feasible the least infeasible candidate's (null if that is not computable).
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/OptimizationJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [optimizations]
      operationId: cancelOptimization
      summary: Cancel an optimization job
      description: |
        A queued job is `cancelled` at once (200); a running one is asked to stop (202, state
        `cancelling`) and becomes `cancelled`, without a result: the search stops at its next
        candidate evaluation, but the Monte Carlo studies are not interrupted (the start's, which
        runs before the search, and the best design's, which still runs after a cancelled
        search), so with a large `study` this can take a while; a job that has already ended is
        409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/diagnoses:
    post:
      tags: [diagnoses]
      operationId: createDiagnosis
      summary: Start a diagnosis of a recording
      description: |
        Validates the request (422 naming the field) and queues a job that compares a recording
        of a real machine (commanded joints and measured platform poses per stop, in execution
        order) with the simulation of the nominal geometry: the baseline residuals located per
        component, per leg and over the workspace; identifiability of the 60 geometric parameters
        and a geometric calibration over the identifiable directions; forward selection of
        missing-physics effects (backlash, lead_scale, lead_periodic, thermal_growth, compliance)
        kept only when the held-out stops (the last `heldout_fraction` of the stops) and the
        information criterion both say so; and the findings with their evidence. The recording is
        CSV text in `recording_csv` (format: the recording format, see DiagnosisRequest); a CSV
        error is 422 with pointer `/recording_csv`, the line and column being at the start of the
        reason ("line 3, column t_s: not a number"). Answers 202 with the job's `Location`.
        Diagnoses are deterministic: `seed` is always 0.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/DiagnosisRequest'
            examples:
              recording-a:
                summary: examples/recordings/recording-a.csv (600 random stops of a simulated prototype, with temp_C and load_N)
                value:
                  preset: paper-prototype
                  heldout_fraction: 0.3
                  screw_lead_mm: 10
                  recording_csv: |
                    # synthetic Hexaglide recording: hexaglide synth, paper-prototype, seed 101, pattern random_stops, 600 stops
                    t_s,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,temp_C,load_N
                    11.278,-35.847341,-36.662998,-36.405721,-39.800597,-43.712358,-37.870886,-6.209517,14.399616,239.381774,1.3510165,-1.7981998,-1.7797571,20.0358,214.326
                    19.964,-12.552082,-13.726850,-18.619164,-18.349458,-13.775717,-12.363132,-0.239427,-20.724853,262.488374,0.9942942,0.0850226,-0.7204311,20.0269,239.625
                    27.417,2.902424,-2.211057,-1.493803,2.073293,6.751087,5.776058,10.002473,-6.621648,280.281989,1.1798855,1.8497219,2.1393881,20.0746,108.018
                    34.377,8.569552,7.493043,6.705994,14.390997,11.336352,4.517362,-25.262188,1.640219,285.779606,-1.3260778,2.6150769,-0.0435010,20.1086,49.6148
                    44.000,-12.774158,-12.525990,-5.137690,-0.043427,0.122039,-6.067593,22.420718,13.014575,270.798842,-1.6215969,2.5466049,0.4961344,20.0955,198.937
                    53.060,25.090580,24.530461,24.374704,22.282105,26.594128,29.467200,19.894932,-8.396190,302.703623,0.9128107,-0.4964011,-0.5041989,20.1171,59.3696
                    63.451,6.220403,9.556370,14.011246,15.299512,5.766808,1.532399,-21.258356,28.016698,284.374941,-2.1491385,-0.0116819,-0.5791059,20.1434,161.78
                    72.937,-5.322439,-8.968498,-4.881477,-4.675656,-7.328808,-5.020047,1.909101,19.956442,271.408889,1.0440151,0.3283258,0.8273710,20.147,160.713
                    81.768,-23.863522,-19.359328,-17.894476,-18.221469,-18.898450,-22.591935,4.939421,-0.224506,258.119508,-1.8612711,-0.1159217,-0.6813830,20.1795,93.2893
                    90.831,20.084939,21.302538,28.759020,33.914834,31.972721,28.171547,24.564110,18.980947,303.561057,-1.7293438,1.9148418,-2.6881824,20.2051,37.2617
                    99.437,20.597514,26.388137,22.343394,19.733641,17.554515,13.999888,-23.932183,-10.623551,296.953006,-1.9499269,-1.4299328,0.1326144,20.2113,24.9949
                    106.500,27.714839,23.476400,19.569941,16.165751,11.702995,19.960897,-28.625607,9.479034,296.117957,2.8093876,-1.9942667,-0.8188445,20.2411,66.8184
                    114.412,3.182411,-3.025919,0.728511,1.580934,4.038696,9.501809,24.578999,10.764206,279.434253,2.4659709,0.7341323,-0.3561061,20.2877,178.471
                    126.400,38.995368,38.416308,45.780107,44.775044,40.876401,43.737758,19.022755,28.791037,317.827533,0.1880112,-0.4022081,-1.4579438,20.2911,78.9158
                    139.193,-30.153653,-29.072777,-34.036501,-32.089946,-31.965670,-34.346914,-20.169338,-14.182602,245.053058,-0.4387341,0.3718521,-0.8038300,20.2884,56.1046
                    149.843,-8.188666,-1.520047,-2.065975,-6.765714,-3.733274,-3.777252,21.164735,-12.812436,272.631271,-1.4760410,-1.6437960,-2.0490920,20.3555,137.278
                    158.927,-38.235706,-29.678118,-29.513242,-35.930918,-40.107601,-42.958106,-11.720257,2.907260,241.927714,-2.6562742,-2.6525290,0.5254579,20.2885,195.661
                    167.941,-26.482643,-19.758485,-18.435587,-22.815232,-21.702527,-25.470799,10.299367,-6.267539,255.548042,-2.2134325,-1.4067791,1.1314331,20.3226,246.026
                    177.289,28.965222,27.136212,26.235205,26.333815,23.503350,22.903467,-22.908260,5.344247,302.949237,0.0087979,-0.0299545,1.9602160,20.3593,124.933
                    190.155,-29.768382,-33.134754,-31.724930,-33.243481,-35.436387,-33.222766,-10.040065,12.277018,244.983284,0.9848611,-0.3235098,2.2723995,20.436,52.9298
                    202.546,18.485134,18.825433,16.642679,22.755948,25.367414,21.330726,2.166311,-14.329951,298.390767,-0.7503054,2.2806037,-2.5534846,20.4222,128.111
                    210.950,33.421839,41.792217,45.298943,38.499256,34.445338,34.623481,10.605132,12.597363,315.713300,-2.1565831,-2.8441266,-1.8570138,20.41,147.341
                    222.267,-8.660987,-15.761718,-13.077907,-16.740480,-21.848831,-13.575835,-13.739439,28.383193,261.196210,2.9259951,-1.1268764,2.0560031,20.4337,28.9913
                    232.135,14.086450,14.469717,6.444766,1.818379,0.049858,6.969810,-26.619855,-10.463325,283.811923,2.0116543,-2.5421857,-2.7520329,20.488,191.279
                    242.562,-43.675901,-36.693319,-34.362302,-36.044490,-31.282549,-37.442919,27.914391,-14.029583,239.618771,-2.6583482,-0.1007811,0.5652326,20.4837,236.926
                    254.216,-2.729213,7.269183,4.508799,-1.863785,-3.696231,-6.753896,-10.205548,-10.821103,277.294251,-2.7429346,-2.7558168,-0.7211349,20.5006,198.112
                    262.304,-22.165278,-21.099731,-14.938611,-18.278083,-21.727443,-20.446981,11.607226,22.989446,257.114667,-0.2948448,-0.9298600,0.6796726,20.5514,185.605
                    273.471,29.703568,27.398912,31.377475,29.792940,32.854849,35.046535,25.165022,5.085672,307.937777,1.1035688,0.0669106,1.2975245,20.541,223.108
                    283.341,12.311133,8.194751,2.747816,6.059892,12.676242,10.440915,-8.553432,-27.452753,285.231381,0.8279732,1.2418506,2.6067299,20.5776,242.734
                    292.444,36.950438,35.648821,34.615361,29.786126,30.445946,35.901636,1.682998,0.319890,312.206567,1.5614980,-1.8020953,0.3579381,20.5808,138.09
                    299.583,27.531747,26.598153,23.369581,19.854692,19.987599,22.126099,-16.111471,-6.072008,300.903701,0.6930147,-1.4288827,1.9331223,20.578,5.18481
                    308.583,38.120061,38.400318,41.205803,43.400732,38.130274,37.720560,-6.442475,18.725984,316.937333,-0.3966739,0.2962903,-2.1874359,20.568,222.76
                    316.254,28.840823,34.534285,31.632130,26.695296,33.196103,33.645919,23.668344,-25.841806,307.090139,-0.8752824,-1.5524213,-1.3975218,20.611,227.531
                    325.822,-19.857761,-20.559291,-22.610030,-18.119194,-18.265239,-22.272711,-14.964450,-6.639861,257.449279,-0.6144607,1.5323856,-0.0093118,20.5761,127.61
                    335.227,19.298460,24.284138,19.808123,19.234607,22.739857,18.569002,-2.745322,-25.143261,297.610322,-1.6351879,-0.2685626,-0.4704819,20.6151,26.0596
                    345.927,-35.836476,-37.776431,-35.298447,-30.043753,-36.262742,-40.987583,-25.749908,18.766718,240.075513,-1.0784208,1.8768450,1.0865315,20.6711,40.2672
                    354.815,-36.323267,-34.147244,-28.933583,-29.114697,-30.367605,-29.819274,24.125260,14.405735,245.129911,-0.8738154,-0.1570561,-2.6151313,20.6591,178.651
                    364.153,-19.145047,-25.868318,-24.966550,-21.555675,-24.134197,-19.821955,-7.883349,15.552145,255.065036,2.3232611,0.9886732,-1.1569746,20.6611,6.25446
                    374.053,39.223114,33.298997,37.739406,36.993796,32.619340,37.616684,-4.427647,27.978471,312.823544,2.0142936,0.0084678,1.3339041,20.6845,145.751
                    384.946,-33.537715,-36.504060,-36.187440,-33.477763,-28.092125,-29.032692,16.378353,-10.449729,244.689705,0.7506909,1.4684546,0.9149386,20.7018,53.7867
                    396.653,1.485268,-4.470068,-0.468092,-0.517013,-2.436810,4.193259,10.356854,22.298488,276.643488,2.4829301,-0.0116547,-0.8495964,20.717,202.516
                    406.844,22.797672,22.727829,29.799958,28.592981,24.007622,22.983747,4.076444,26.979094,301.840692,-0.6227958,0.1235244,1.9020108,20.7116,78.1829
                    415.983,28.743500,27.873031,28.202174,34.759504,41.525713,34.316677,16.757908,-19.547068,309.464735,-0.9999966,2.9824504,1.1281661,20.7081,158.773
                    422.668,37.255746,35.521683,38.508424,37.019416,33.705990,37.319368,1.309022,18.457187,314.136061,0.9278439,-0.6780307,-0.6250141,20.7731,152.28
                    435.486,-30.890138,-37.053662,-41.624481,-34.807360,-26.032585,-26.485009,9.789105,-27.575121,243.655340,1.8322248,2.8834425,-0.3461569,20.7514,173.111
                    444.232,-23.926511,-30.202953,-29.522361,-24.163945,-20.781070,-20.189827,9.346162,-1.724577,253.326883,1.6392920,2.3265702,0.1121004,20.7257,55.8646
                    451.943,2.977547,2.574431,4.495978,-0.577667,-2.927364,3.342986,6.323034,14.663711,279.407170,1.2735245,-2.0871706,-1.0172284,20.7766,113.582
                    459.053,-4.293347,-4.353044,-5.304398,-6.991727,-3.281954,-1.746310,12.366940,-9.973182,273.446106,0.5687860,-0.4288448,-0.0712365,20.7514,10.2446
                    469.260,25.685607,24.664889,28.499947,35.514586,29.095460,22.128694,-21.772709,20.414402,303.993923,-1.7669260,2.5681385,0.6477413,20.7718,112.631
                    479.983,36.480510,44.680693,41.072903,34.647838,35.051504,31.391618,-12.015940,-17.504400,314.553105,-2.4730697,-2.6380370,1.5666080,20.8171,10.7475
                    486.825,37.684735,41.702972,45.048886,49.187399,40.015532,32.815069,-25.773662,22.202732,316.893466,-2.8198814,0.9364590,-1.1088878,20.8052,25.5018
                    497.156,3.331397,7.522413,10.169658,1.293779,3.866319,5.574700,21.988113,-1.295244,282.514343,-0.2721243,-2.7710700,2.5193257,20.7792,133.459
                    506.080,10.854945,7.602912,6.575181,3.562685,6.738031,13.835584,14.678380,-3.188009,286.021502,2.3890601,-1.0457223,-1.0829237,20.8562,31.1641
                    517.599,34.874501,26.006556,28.892169,33.636370,40.577677,42.696428,28.300195,-2.452804,311.008938,2.7633161,2.6211151,1.6479303,20.7746,91.2183
                    529.977,-3.340112,-4.240172,0.365825,2.680787,-2.609015,-6.483544,-13.360064,21.509728,274.628443,-1.1580054,1.1824446,2.0437074,20.8161,198.034
                    540.291,-9.329599,-13.906484,-18.567855,-15.025864,-12.110786,-8.938623,-4.778951,-12.909808,264.897014,2.0773669,1.1535270,-2.2277651,20.8285,87.0197
                    548.470,-7.396856,-3.025623,-7.814575,-6.606476,-4.058278,-8.119800,-6.007715,-22.952056,270.916573,-1.4481465,0.3261780,-1.6655475,20.8773,25.2863
                    555.872,-33.219483,-29.178868,-32.487975,-30.358762,-31.492476,-34.776187,-11.840625,-9.844669,245.811506,-1.3174074,0.3688342,-2.9234640,20.8479,249.205
                    563.026,-39.053617,-28.333205,-31.682257,-37.568092,-36.203777,-39.649386,2.532290,-20.351334,241.973701,-2.8682095,-2.3470031,-1.4612346,20.8465,17.321
                    576.441,42.883159,41.096301,32.094254,33.301549,36.913825,38.189659,-21.277139,-27.920902,313.079341,1.2974227,0.0945005,-0.8885871,20.8239,233.1
                    586.347,14.591537,19.302545,26.233703,28.404338,27.217711,22.018811,26.107989,12.734813,299.436138,-2.6762331,0.9919506,-1.8740700,20.8482,192.974
                    596.492,32.397171,33.184248,42.513292,48.287882,43.899509,36.848338,11.998967,27.325986,315.911694,-2.2295252,2.5819214,0.1437837,20.8564,109.916
                    607.671,-23.854486,-30.470522,-34.486650,-30.575532,-22.311101,-20.905703,8.646612,-23.650918,249.838290,2.3288115,1.7598820,1.0262213,20.8222,212.575
                    619.044,18.347160,13.927362,7.517435,6.948892,8.247618,13.748973,-18.871592,-11.842413,288.705787,2.5502811,-0.6067331,-0.7275731,20.8714,171.376
                    628.680,36.290611,34.998265,35.748425,41.250892,38.510325,32.568023,-20.032528,5.228197,313.945370,-1.2537414,2.0736926,1.3791786,20.8618,47.7778
                    641.562,-15.514047,-20.543677,-26.225177,-18.661975,-15.804875,-16.260683,-13.930338,-17.114510,258.379984,1.5157383,2.6293294,-2.1118886,20.8309,55.1196
                    650.404,-17.284162,-16.203747,-15.675459,-16.030149,-18.945876,-20.275514,-11.500556,6.642820,260.529787,-0.6638104,-0.2699027,0.3616562,20.8607,201.364
                    659.709,-4.666183,-2.916665,-7.005288,-11.680109,-14.383726,-13.767230,-29.792936,-3.968359,267.278087,-0.4150786,-2.1266075,1.9304716,20.8689,105.858
                    669.618,-0.838816,-6.354745,-6.480637,-8.243153,-5.019806,1.721629,12.896221,0.147694,273.760200,2.8438019,-0.4097512,0.2415439,20.8653,36.0695
                    678.895,-31.132588,-26.028898,-31.550561,-26.345326,-24.004385,-34.105433,-18.234578,-28.418663,246.971520,-2.9214994,1.7556154,-0.4463788,20.8753,187.309
                    691.472,30.145090,26.586918,27.664015,26.484276,25.647202,29.312440,-1.283589,9.277418,305.763671,1.5103612,-0.3291595,0.7537540,20.8771,53.9084
                    698.160,24.785773,27.779182,30.667538,26.536543,23.574661,24.519647,3.524349,12.561596,304.265716,-0.6610990,-1.5596481,-0.0646460,20.8652,120.26
                    705.022,17.347486,16.999484,15.181702,10.439078,17.599609,22.228464,25.530873,-17.982404,292.862254,1.5009624,-1.3968005,0.1131168,20.9036,139.316
                    715.036,35.219363,29.970661,31.040276,37.284998,42.974906,44.925053,29.362719,-6.275216,313.221518,1.3846977,2.6783730,-2.9951451,20.8603,217.884
                    725.431,18.495679,12.948930,15.028893,22.932380,22.408598,22.311985,4.207107,9.850056,297.056291,1.0621801,2.8037317,-2.3419418,20.8638,51.9458
                    735.985,30.787879,28.287221,27.743621,26.050143,18.923026,22.950797,-30.177876,19.816585,301.293070,1.1713414,-1.2129173,-0.0592970,20.8774,59.6882
                    747.355,-9.922790,-4.239162,-2.538002,-7.522717,-18.340629,-16.618203,-24.330496,26.863379,265.566236,-1.1024415,-3.0205782,-2.4168292,20.8943,146.731
                    754.963,-7.390342,-12.196797,-4.002284,-1.172319,-2.362756,-2.730438,17.888618,25.156610,271.265136,0.7527891,1.9539474,1.9192636,20.8801,90.6789
                    766.167,35.530170,40.650572,41.539168,36.128460,37.563322,39.946346,21.908679,-3.139688,315.789475,-0.7637857,-2.0110397,-2.2393619,20.8507,175.485
                    776.553,8.600779,7.680208,-0.189513,7.250891,10.711212,7.209158,-17.166722,-28.412252,282.757991,0.1613148,2.6187219,-3.0162111,20.8499,234.864
                    784.055,8.647382,10.162545,15.113238,19.926208,21.605260,16.118855,24.199795,3.219056,292.285884,-1.7391137,2.2006377,-1.0776607,20.8471,142.568
                    794.477,-14.669165,-16.107607,-19.167168,-14.942348,-15.977258,-15.986549,-13.185598,-3.781873,261.705986,0.5871343,1.1077745,-2.8284207,20.8607,155.807
                    804.096,-4.463999,-4.394998,1.819980,7.237673,0.221798,-2.173400,0.073250,29.622587,276.066974,-1.0483316,1.3174973,-3.1196208,20.8303,90.9631
                    813.697,-29.246045,-23.670984,-20.863001,-22.508019,-29.521143,-30.226480,-5.539997,19.158274,251.381840,-1.6687704,-1.4538483,-3.2318888,20.8482,18.5334
                    821.479,-11.854868,-16.065084,-16.761101,-21.524742,-24.368997,-16.983227,-14.228851,12.762140,259.583052,2.3827532,-1.8826127,1.2228053,20.8299,207.075
                    830.642,40.213630,30.616398,33.414736,40.657291,35.606226,36.735955,-21.654237,25.661968,312.080504,1.9598108,2.7549485,0.9698824,20.8432,240.595
                    841.010,38.655286,39.713428,40.188120,46.553376,41.187219,36.606538,-18.685087,10.170347,317.779958,-1.2141768,1.6773789,-2.9066138,20.8538,104.402
                    852.518,-23.960982,-29.427693,-27.852633,-26.829641,-32.073957,-29.432194,-21.983383,21.442781,248.001450,1.3616261,0.3679716,1.4627344,20.8245,227.393
                    862.246,-16.394300,-14.507498,-23.917003,-26.956712,-25.114258,-24.207045,-28.169075,-27.030502,253.154439,0.2936384,-1.6879952,0.0060548,20.8517,187.232
                    870.670,-42.227841,-33.503916,-26.948142,-35.102222,-38.447075,-39.653704,20.114284,17.077520,240.833508,-2.5249149,-2.7714242,0.4015659,20.8183,247.947
                    879.401,5.044662,10.310445,6.296070,2.684268,5.794686,5.322106,3.843469,-20.696485,283.260533,-0.9447490,-1.4116395,-1.3432120,20.8513,136.462
                    887.563,-25.185557,-24.413467,-18.491154,-15.992017,-14.811370,-18.835643,23.752735,8.290102,257.333759,-1.1652523,1.5120660,0.4257182,20.7949,98.6147
                    898.096,-40.743564,-36.160779,-31.332973,-37.698507,-40.424841,-40.971702,8.374679,14.716805,239.782592,-1.3340918,-1.9536207,1.9708662,20.8284,69.7847
                    910.505,32.624691,31.892389,34.667300,31.831276,29.819792,31.563524,0.414521,13.014444,310.001477,0.3684331,-0.7967712,1.4791789,20.8303,247.507
                    920.607,32.732185,34.260720,31.956267,33.723960,32.754028,29.674619,-14.997067,-6.307608,310.282347,-0.8995050,0.3974687,-0.4437328,20.8281,8.57312
                    930.774,-36.612429,-38.210331,-31.476945,-30.408625,-33.568602,-31.079237,19.340762,26.203668,242.446244,0.3318677,0.2585263,-2.0618708,20.827,87.94
                    942.653,23.314139,25.411067,27.349927,21.159047,13.002503,16.893469,-19.369998,25.080031,297.340499,-0.0057676,-2.7850156,-0.0299222,20.8226,228.914
                    951.022,10.667089,18.274384,11.728758,10.022534,11.428742,7.413128,-13.398444,-26.576694,287.983272,-2.0554550,-0.9457146,-1.9701628,20.8182,44.9319
                    961.632,-9.951001,-18.723197,-18.322174,-13.549686,-13.876732,-11.108729,-9.262421,9.415715,263.675081,2.4744676,1.9249670,0.9772439,20.842,225.903
                    973.978,35.647206,32.209429,30.227307,26.648440,26.013810,33.664618,-4.888652,4.081670,308.958865,2.5058530,-1.6217746,-0.8856738,20.8407,123.408
                    986.270,-14.792069,-19.811068,-15.619125,-18.706932,-21.932118,-15.225209,2.908200,25.274567,259.244190,2.2909473,-0.8874035,1.0504565,20.8354,180.981
                    996.046,13.386425,10.133458,5.415044,0.277558,-3.009814,6.127807,-24.759725,4.797738,282.321576,2.8720818,-2.6154178,-0.9825518,20.7739,12.1935
                    1005.475,-7.609966,-3.294469,-5.108673,-2.401338,-6.455162,-12.015133,-22.777218,-1.184034,271.025888,-2.0656364,0.4738368,-1.5999159,20.8005,240.634
                    1015.556,-24.307249,-23.812646,-30.149964,-27.552563,-23.569638,-24.882445,-7.244257,-25.517260,251.059194,0.1378344,0.8629069,-1.8916823,20.837,26.2939
                    1025.091,19.287741,17.266146,15.822070,17.247305,26.350746,26.287745,27.260986,-23.625793,295.896502,0.9326450,1.0927797,0.3227741,20.8305,8.77743
                    1033.629,17.002555,18.106513,14.132603,7.720119,14.025486,21.324071,22.721625,-20.316020,291.675345,1.5931747,-2.2391050,-2.1670918,20.8361,72.6471
                    1042.559,1.945606,4.691872,12.650172,14.399019,12.844278,7.527502,21.520861,17.252682,285.682626,-2.0808434,1.2183692,0.4793199,20.8079,247.931
                    1051.875,-15.190024,-18.976939,-16.151335,-16.881248,-19.699795,-14.677486,2.268638,19.230847,260.577329,1.7007580,-0.3884693,-0.7036865,20.8216,155.445
                    1061.154,3.969471,3.319371,1.323697,3.219972,10.452052,9.737949,20.660255,-21.873415,281.703712,0.3320350,1.1042091,-0.7409237,20.8543,82.7031
                    1070.173,2.337800,-2.378932,1.443671,9.071647,2.674709,-1.558797,-23.509722,24.478021,277.757952,-0.4015875,2.8795603,0.9933013,20.7981,10.0443
                    1080.395,-26.205793,-22.166578,-20.473329,-21.983600,-20.869107,-25.653706,6.012373,-4.353106,255.284861,-1.8670771,-0.2448719,1.8965482,20.8203,99.7064
                    1088.847,-0.325486,-5.796978,-9.775592,-11.627963,-0.703928,3.511704,20.527241,-28.734675,271.468503,2.9827467,-0.3017038,2.6040549,20.8001,161.129
                    1096.492,-27.524277,-27.081141,-19.606405,-20.017982,-21.523596,-20.795943,27.007887,21.561531,252.975245,-0.3938967,0.1227634,-0.9573063,20.8131,185.648
                    1108.849,28.383109,26.091362,22.354978,24.991126,30.343139,30.683111,5.561734,-20.055009,304.527836,0.9507459,1.1208130,-0.8942854,20.8264,145.232
                    1119.740,6.170642,3.051448,3.028034,-1.621905,-4.538673,4.024689,-4.456223,14.625132,279.494267,2.4700625,-2.1055798,-1.0255998,20.8282,185.17
                    1131.314,-33.788625,-38.202443,-37.796906,-37.706958,-33.600784,-32.000508,9.744455,-4.590508,242.502584,1.5963487,0.5067463,2.3379111,20.8515,47.2693
                    1141.856,14.449678,15.410442,15.115197,17.927264,12.826954,9.144771,-25.244847,8.324191,290.949452,-1.1595220,0.6259002,-0.3091168,20.8499,121.506
                    1151.426,22.073526,17.215820,20.660044,20.434917,21.236151,25.742912,15.666521,12.382716,298.693399,1.9677379,0.2737500,0.2783888,20.8355,185.159
                    1162.681,38.675972,43.315574,41.240478,36.923500,30.550112,33.088229,-21.141538,8.857118,314.420999,-0.3434995,-2.5811629,-2.8890829,20.8067,228.998
                    1171.399,-1.258477,-1.239653,-1.102583,-3.747382,0.858185,0.800337,13.921558,-10.604320,276.685647,0.3335617,-0.5638300,2.2698301,20.8187,108.825
                    1179.187,16.771090,13.102070,11.143067,16.353404,15.942285,17.472455,-6.342728,-0.218093,293.286415,1.3134113,1.5402803,-3.1250317,20.8456,34.9735
                    1187.587,42.381342,37.496717,40.083770,40.849680,35.055932,39.963952,-11.871441,26.221352,315.834779,1.8589705,-0.1311363,-0.9772092,20.8598,137.366
                    1198.266,-17.644370,-10.193632,-11.946368,-14.991622,-17.549246,-21.688716,-13.666470,-5.707115,262.168652,-2.4994331,-1.4807873,-0.4328264,20.8045,24.008
                    1208.630,-9.942991,-11.599503,-8.175285,-14.845620,-20.770400,-14.296668,-8.651620,27.444069,263.241152,1.3510567,-2.3889578,1.4715534,20.8495,75.6012
                    1218.030,-15.093009,-8.959468,-14.480891,-19.822827,-21.072275,-21.753820,-21.529973,-14.487936,259.990394,-1.2431498,-2.4998830,-0.2842895,20.854,3.31242
                    1226.219,-26.677131,-19.003806,-13.794003,-19.865233,-28.984670,-31.714062,-12.968020,27.028224,253.037584,-2.8727370,-2.3886898,0.8900480,20.8468,169.35
                    1236.091,0.381349,3.972655,5.204629,3.095399,3.973111,1.325323,7.225831,-3.242507,281.167950,-1.3245855,-0.5741685,0.8620760,20.8522,165.671
                    1245.485,-19.294183,-16.582577,-22.729306,-26.241872,-27.416654,-23.452696,-16.369966,-10.856750,254.792887,0.7314693,-1.9557742,-3.1839559,20.8612,57.5518
                    1255.206,15.393125,11.836928,9.687933,6.489295,11.776686,20.405282,22.139071,-9.691003,289.640044,2.7928519,-1.0529479,-2.0422677,20.8826,74.8444
                    1262.983,1.899595,-2.117913,-8.091203,-4.038148,3.704173,6.822008,12.127139,-27.829573,275.958919,1.9776510,1.7629116,-3.1481361,20.8733,98.951
                    1271.022,16.842391,16.906419,16.509666,11.789112,5.838041,8.553592,-26.919840,14.938196,288.990754,0.1824006,-2.0056621,1.5754203,20.9291,178.158
                    1281.946,-15.203051,-15.748469,-18.881092,-23.568686,-14.770686,-11.345048,22.553117,-25.327831,259.236875,1.5360210,-1.3912778,1.3926930,20.9272,249.368
                    1293.347,40.578582,33.042494,33.999307,36.863570,41.155644,46.839600,21.177917,0.630345,316.085955,2.9240379,1.3683242,-1.1901065,20.8804,152.906
                    1302.083,0.342684,5.900181,10.116858,8.115513,-0.822110,-5.003807,-19.313598,24.632304,279.310729,-2.6676483,-1.0297555,0.3734810,20.92,246.751
                    1309.126,-9.223312,-0.467081,-3.040358,-7.316858,-12.413813,-16.783066,-26.515253,-2.588081,268.568040,-2.8994996,-2.1852425,-0.2710884,20.9089,169.114
                    1318.952,-32.674282,-30.918325,-20.264900,-14.730046,-18.972240,-25.730939,21.503184,29.604205,251.547644,-2.5110428,2.3929278,-0.7968480,20.9217,81.015
                    1330.155,10.096379,10.968441,10.709989,16.484814,19.800266,11.269982,0.021358,-14.736527,291.057903,-1.8693841,2.4264543,1.5037870,20.9437,99.2428
                    1339.652,29.203887,31.675624,36.572112,38.320134,29.428080,24.016155,-22.292654,27.373632,307.149575,-2.3449088,0.5460831,0.8843724,20.9665,215.306
                    1349.146,-18.576756,-17.933431,-17.955594,-21.253348,-24.701338,-19.386383,-2.365900,11.357630,258.002418,0.9347363,-1.8487463,-2.7501661,20.9641,106.178
                    1357.274,2.086354,4.890142,0.668298,5.087710,7.402229,1.177306,-9.853235,-21.467817,280.666495,-1.6135188,1.5403615,-1.1983709,20.9703,63.5274
                    1366.214,-23.857023,-27.280030,-28.348128,-28.967536,-34.333328,-29.500044,-23.363104,15.615774,247.886410,1.7362464,-0.8528133,-0.9587834,20.9805,214.505
                    1374.617,6.303047,9.112723,4.235683,11.843590,13.599656,5.959785,-12.839621,-22.555189,285.321312,-1.8200396,2.6945885,-2.8638732,21.0031,181.214
                    1386.524,-32.953141,-37.209487,-34.001136,-28.953140,-26.798603,-28.884384,12.076555,4.182020,246.482099,0.5112016,2.3879416,1.0028547,20.9959,208.625
                    1395.290,-29.432117,-29.394349,-34.596022,-40.314284,-35.541202,-29.141551,6.818390,-19.278252,244.324942,1.8155871,-2.1748083,-0.9336496,20.9968,155.255
                    1403.782,12.489382,4.155160,-0.277454,1.317145,0.612421,5.775938,-27.924379,-0.061448,280.633125,2.9540137,0.3240534,1.2721313,21.0117,192.434
                    1412.789,-14.552237,-11.814256,-8.205350,-2.997856,-10.993377,-18.704477,-23.261624,20.544515,265.027655,-2.6941543,1.5536915,-0.4649406,21.0357,139.588
                    1424.251,-36.451337,-44.247385,-45.929709,-41.133138,-33.707012,-30.182890,19.367409,-13.898628,238.469116,2.8135858,2.2012436,-0.6715159,21.0381,119.536
                    1434.364,-33.799425,-26.386634,-23.434540,-30.454922,-39.163273,-41.628965,-22.352773,21.091660,243.772981,-2.7636067,-2.7530812,1.7843252,21.0738,124.537
                    1444.600,2.920366,3.383558,-3.747749,-7.761581,-5.788229,-1.431493,-14.208373,-19.016023,275.028899,1.3192492,-1.8794253,-1.0026075,21.0756,41.1561
                    1454.667,18.701889,16.612392,9.011666,13.350955,17.429921,14.934027,-20.142349,-27.952293,290.758726,0.4278902,1.3818140,-0.0043917,21.1155,168.778
                    1464.404,-29.368364,-21.816300,-19.004964,-22.723138,-22.889552,-27.077556,13.729454,-0.518575,254.100332,-2.6447873,-1.1924509,0.1073774,21.1147,166.128
                    1476.433,31.165544,25.688210,27.379872,29.795351,30.954367,36.691411,17.061878,8.546855,307.767956,2.2356222,0.7938131,-2.7677092,21.1101,221.778
                    1484.764,30.603845,32.003978,31.379932,34.004696,39.202341,35.139992,15.482479,-17.536580,310.874543,-0.9343037,1.3226932,-0.2430055,21.0899,198.505
                    1494.148,39.513633,33.513055,34.421932,37.529200,36.867581,38.022328,-8.264230,8.454796,314.658026,1.4660874,1.3639282,1.4207229,21.1555,210.553
                    1504.587,-12.182047,-14.186914,-14.313892,-8.284721,-10.371873,-13.827731,-14.386391,3.748508,265.640915,-0.3245781,2.0338913,-0.7578623,21.1408,213.515
                    1515.320,26.005089,23.946910,24.227334,19.718808,21.020370,28.990803,15.867963,4.134143,301.708126,2.1414692,-1.7334619,-1.6201900,21.2276,87.7526
                    1521.610,28.991550,25.285664,23.466230,19.285356,23.064170,32.183066,16.492893,-4.999244,303.033446,2.9471742,-1.5154284,-1.4707676,21.1797,52.5271
                    1530.606,1.849605,2.805115,4.445602,6.769148,11.601808,5.306190,14.377239,-12.297833,282.965197,-1.2535913,1.4232715,2.5773405,21.1951,75.836
                    1540.930,37.272394,34.378422,28.752035,33.275662,40.927758,41.989511,11.278629,-29.118188,312.283681,1.2920920,1.9644416,-2.7574894,21.226,157.366
                    1550.006,7.958032,15.318864,12.848466,4.640770,11.496055,11.114613,22.979516,-27.037400,286.167402,-1.1804117,-2.8080838,0.8871025,21.2281,54.575
                    1559.855,-3.834123,-3.298238,6.003827,4.939828,3.082945,2.844315,28.931402,25.803039,276.703875,-0.5585532,0.2529793,0.4234032,21.2261,172.265
                    1566.539,-2.940368,2.400371,2.075217,-4.086247,0.339900,-0.696085,17.768849,-15.339687,276.631489,-1.0400064,-1.9901222,1.5097482,21.2786,152.154
                    1575.506,28.592833,35.060662,32.993861,31.657401,32.424429,26.886409,-5.309889,-14.874207,309.053518,-2.4815084,-0.5928059,0.1456339,21.2609,209.089
                    1584.535,24.674949,21.030735,19.465750,20.327928,22.236128,24.764893,-0.574314,-4.273971,300.370797,1.5118630,0.3491346,0.0042311,21.3138,122.338
                    1595.978,-42.361930,-37.112383,-33.288050,-31.262931,-31.986950,-36.579042,18.617412,4.519387,242.044217,-2.5157935,0.7128602,-2.7627329,21.3077,138.17
                    1607.127,34.943824,36.105214,40.577846,39.066871,39.324918,36.911922,12.308505,7.582053,315.656984,-0.8031167,0.0531235,2.3382931,21.3682,231.015
                    1617.221,45.529032,44.001739,41.892816,36.178725,33.687308,38.719770,-19.491764,5.209543,317.422340,1.2738489,-2.2867922,1.8226978,21.3327,97.142
                    1629.164,-9.688106,-16.503151,-19.886353,-13.725858,-10.662910,-8.079686,-2.585361,-9.097061,265.012756,2.3661334,2.2115956,-1.9963889,21.3716,203.214
                    1639.388,-34.626232,-29.951336,-32.275236,-37.402540,-31.728972,-30.288117,22.229664,-20.724399,243.600997,-0.4352297,-1.6815728,-1.1469037,21.4148,73.6559
                    1652.799,38.494092,37.734878,41.985886,38.550767,35.928589,40.682992,12.087233,19.925136,316.047346,0.9062731,-1.2904197,-0.8112751,21.406,239.597
                    1664.640,-11.335968,-19.611466,-17.913297,-13.920102,-11.633429,-7.161732,12.164903,7.094188,264.296390,2.8044917,1.7561026,-0.3783949,21.4563,86.6918
                    1675.286,9.134391,2.217562,-1.365131,4.510462,14.225972,13.300194,12.035180,-27.487097,283.359077,1.9712467,2.5945297,1.6244989,21.4325,73.8922
                    1685.789,-23.738445,-19.622116,-12.879280,-14.775625,-15.758116,-17.229636,27.800907,14.785641,258.835054,-1.6243100,-0.4216395,-0.9440904,21.4598,9.55621
                    1698.058,31.791344,37.617979,47.265808,42.784032,40.147962,36.230203,25.411380,22.502715,315.096485,-2.3694452,-0.7675357,2.1109836,21.4933,230.285
                    1711.525,-28.375113,-30.862939,-36.388488,-28.908215,-23.317430,-27.510417,-5.898652,-27.204963,247.393043,0.1636317,2.8616130,-0.9514270,21.503,56.0961
                    1721.074,-3.757122,3.295695,1.069792,0.867008,6.428399,0.029973,15.013865,-27.256552,277.547706,-2.6185638,0.1909314,-0.6837853,21.5512,130.403
                    1731.385,-30.127382,-32.036467,-38.390958,-41.080702,-40.369810,-38.558160,-28.664364,-14.221150,239.301496,0.8277934,-1.3618926,2.3699511,21.5625,128.982
                    1740.885,24.110927,28.887388,31.215292,28.188228,21.829211,21.355690,-9.441436,17.160653,303.406806,-1.4185301,-1.6443131,-1.4077732,21.5774,46.3678
                    1748.044,33.474208,29.062074,28.823658,32.652760,27.990846,27.411362,-28.274620,13.033640,306.131517,0.5674741,1.2009486,0.8739276,21.6069,32.1464
                    1756.240,4.841064,9.987306,12.253049,10.468621,9.624646,5.369886,4.874173,1.185124,287.019395,-2.1328416,-0.5064545,0.6103032,21.5892,70.4386
                    1765.057,-13.457433,-11.925606,-11.895486,-15.409976,-16.051787,-13.039901,4.507074,2.663814,264.623714,0.2976558,-1.4760583,-1.2158688,21.6435,106.173
                    1771.466,-7.306976,-17.142278,-18.152137,-13.100943,-16.494743,-13.020293,-28.075588,14.343845,261.954104,2.6938626,1.7249121,1.0606773,21.5815,157.421
                    1783.420,32.745589,26.763234,23.601492,26.859767,30.363934,33.848825,-0.165950,-9.824032,307.135344,2.3519883,1.2215158,-0.9468251,21.6455,140.397
                    1793.726,2.388356,2.752804,4.403476,3.465735,-3.321142,-4.467191,-25.537595,19.016133,276.975891,-0.8104829,-0.4969952,1.3902359,21.6837,129.838
                    1801.711,5.334192,1.435963,3.774420,7.247106,12.080408,11.991182,23.631032,-3.302513,284.076652,0.9843895,1.8546312,0.2446398,21.6458,6.21298
                    1812.365,-36.941855,-35.564562,-37.548979,-36.960640,-27.839396,-29.410624,29.192816,-27.702356,240.776248,-0.2076807,0.7636073,-0.5853463,21.7243,56.7589
                    1823.750,26.540706,26.977667,29.549087,24.396814,17.311836,22.944961,-10.054349,26.305159,301.214744,0.8027529,-2.4805408,-1.1158814,21.666,214.162
                    1832.259,-5.243138,-0.293373,6.544624,1.825088,2.460306,-0.090700,28.467068,9.861304,277.202999,-1.6249104,-0.9780123,1.9041927,21.7371,217.192
                    1842.571,20.836892,21.148012,16.347714,13.718413,14.888991,16.838098,-13.234454,-13.129582,294.865166,0.6261115,-1.2457407,0.1061463,21.7518,86.9535
                    1854.007,-20.351257,-17.164263,-9.789885,-6.282018,-9.287842,-14.421989,18.676392,19.210830,263.865467,-2.3489393,1.3597706,-1.7283607,21.7586,96.1065
                    1862.808,-3.178106,-3.723296,-8.150175,-5.205272,1.953444,1.075119,12.307297,-27.652151,273.461197,0.3545490,1.3712521,-1.6538829,21.7709,90.47
                    1872.164,7.560350,8.137519,13.881997,18.190639,14.284437,9.118155,1.590477,19.159352,289.397265,-1.6259586,1.7631019,-0.0124123,21.8026,180.869
                    1881.173,-31.590963,-33.390066,-29.833693,-31.880755,-31.396768,-27.313733,19.448666,11.316451,246.326971,1.1331635,-0.5277388,-0.4774474,21.8123,5.97887
                    1891.565,-7.150046,-8.337896,-11.569434,-6.457488,-4.229894,-5.360275,-1.434642,-12.839839,270.720687,0.2885349,1.7826350,-2.8558228,21.8357,247.195
                    1902.199,-35.065060,-29.455481,-26.248467,-34.328752,-35.634119,-34.506890,12.578485,8.040702,245.288019,-1.0779019,-2.7817000,1.0459759,21.8492,110.076
                    1912.180,11.310236,3.460755,6.108024,13.445463,9.707242,13.144485,-3.964620,22.531308,286.662320,2.2761085,2.1584087,-2.9242992,21.8821,183.186
                    1923.438,45.002503,42.598587,39.917133,37.902765,34.676396,37.122812,-28.259439,4.493995,316.068863,0.8507024,-1.0231800,1.6184991,21.8513,179.684
                    1933.468,14.252708,12.519127,13.084065,8.801419,14.277143,19.687708,27.489062,-6.861368,290.355154,1.8188150,-1.1464763,0.2732337,21.8914,19.7068
                    1943.556,26.277406,32.630171,24.773795,18.529479,18.361894,16.879720,-29.997706,-23.282563,298.115715,-1.4994776,-2.9410228,1.0853983,21.9169,185.193
                    1952.402,-9.787338,-4.466823,-4.718069,-9.748971,-4.643834,-3.835265,28.556977,-15.468760,269.830846,-0.8898531,-1.5616786,-1.2846371,21.9037,134.65
                    1962.507,-7.294626,-10.468054,-10.209009,-12.221679,-9.265639,-6.723704,7.084912,-2.593735,268.802102,1.4507439,-0.3608647,2.2570999,21.8902,205.244
                    1970.969,-4.251214,-5.581406,-13.188368,-18.726599,-16.956652,-9.269987,-15.156243,-16.308260,265.909083,2.4455604,-2.5175464,-1.0354752,21.9038,217.946
                    1982.295,42.817313,45.383893,39.002116,43.982586,45.925460,37.702508,-25.811206,-26.896079,317.804947,-2.0345416,1.5461056,0.3463134,21.9785,98.3062
                    1989.822,33.733677,32.263384,30.644190,26.737536,29.356210,33.613181,4.890784,-6.402937,309.243043,1.4668077,-1.3443673,0.7866264,21.9962,181.366
                    1999.921,-15.155077,-17.916945,-18.458691,-23.433290,-19.323060,-9.016079,28.035694,-2.274988,259.336473,2.7460955,-1.8081007,-2.6834148,21.9601,8.40021
                    2008.206,-26.652270,-31.904374,-34.305690,-31.409521,-23.724063,-19.647893,23.312669,-17.550236,248.518932,2.2976107,1.4613864,-1.8142095,21.9958,48.8431
                    2020.350,19.105959,19.523810,19.546678,18.929820,22.016693,22.275703,13.473913,-7.456482,298.048066,0.1005836,-0.0164112,-0.3124199,22.0068,200.918
                    2032.748,-24.498824,-25.186096,-29.362899,-33.329960,-29.899231,-25.627664,0.103930,-14.728500,249.866085,1.4258149,-1.5431076,0.1180184,21.9755,41.6203
                    2044.461,10.940559,13.347993,15.899935,23.956326,16.802513,8.669577,-20.907580,16.137533,291.711285,-2.4542003,2.3268968,-2.4559290,22.0121,130.47
                    2055.595,30.404688,32.652902,30.797589,38.277422,43.224771,30.700701,-4.484413,-26.064548,311.117599,-2.9754243,2.9812239,2.2990322,21.9977,142.335
                    2063.897,44.973612,39.903274,41.973788,42.074944,34.195989,38.773725,-25.351996,29.736661,315.335000,1.6953949,-0.3643108,0.1582027,22.0247,27.9969
                    2076.225,-21.285837,-13.697433,-14.209209,-19.912187,-17.845494,-22.632541,3.529034,-14.223161,259.549872,-2.5213184,-1.9781753,2.5398352,22.0544,218.666
                    2084.792,5.775910,7.961686,9.801287,9.407129,3.170874,3.354901,-11.684548,17.844467,283.888628,-0.6430548,-0.7952193,-2.0843129,22.0761,194.802
                    2094.833,32.701538,29.999334,32.720208,28.256755,31.279262,38.619578,28.917457,5.831216,308.697205,2.1634894,-1.3015553,-0.4624697,22.0666,4.97091
                    2104.876,32.798525,38.984678,46.907936,41.762550,37.727946,38.077798,25.683552,24.422636,314.963874,-1.9119452,-1.9292442,-1.5516439,22.0963,7.7291
                    2115.024,32.676688,31.006015,27.317702,28.551179,36.095375,37.591870,17.409954,-24.671222,308.562090,1.0873771,0.7804468,-1.2600828,22.052,48.2793
                    2123.109,34.178149,32.762251,29.926780,29.500061,38.064135,41.774217,29.257060,-23.710928,309.598786,1.3475419,0.2980424,-2.0201599,22.1158,45.429
                    2133.485,5.208480,8.974262,15.503305,8.307596,3.679497,8.326620,19.454664,27.031509,284.243887,-0.3625059,-2.8400821,-1.3888673,22.0661,100.558
                    2142.290,1.068891,7.496098,14.133384,4.517324,2.972159,3.695748,23.787361,15.734107,282.185527,-1.3483730,-2.9317956,2.0574110,22.1139,115.587
                    2153.611,29.695341,31.351226,24.628614,24.464685,28.049402,29.299600,-4.288693,-24.840211,304.811596,0.4233318,-0.2110012,-2.8243573,22.1336,84.123
                    2163.787,-6.802035,-14.482178,-14.242129,-11.137658,-13.511671,-12.092158,-22.346586,12.199941,264.816228,1.6392489,1.3847110,2.7430585,22.115,222.745
                    2170.816,-17.119543,-21.072511,-19.369919,-15.132500,-18.940576,-22.055700,-22.412742,13.635817,257.849257,-0.2664021,1.7860477,2.4266678,22.0812,101.266
                    2181.637,30.425719,28.524903,19.923941,15.462374,21.337054,28.669169,-3.152768,-28.459080,300.612519,2.6462708,-1.8200747,-1.2032298,22.1322,221.145
                    2193.426,-36.591786,-32.321861,-33.007452,-37.188895,-41.126184,-38.215260,-5.089617,6.964983,241.671465,-0.3313799,-2.2526767,-3.0477507,22.0889,177.004
                    2203.509,29.882213,20.207460,17.136164,22.352989,26.565341,28.561416,-9.214086,-9.712714,302.018896,2.7833414,2.1359955,2.1410148,22.1504,170.313
                    2212.297,43.839646,39.457497,28.491312,31.989360,34.423974,38.233997,-29.708387,-26.260909,310.937721,2.7232747,0.7973895,-2.9083163,22.1446,7.7896
                    2224.027,-17.593473,-16.954466,-15.697836,-9.142295,-13.693330,-20.253291,-19.148904,9.164998,261.781742,-1.7165373,2.1268299,-0.8467856,22.0974,165.846
                    2233.489,-28.678648,-30.316151,-30.451204,-28.394343,-26.084318,-25.145034,10.636335,-3.944652,249.844533,0.6229035,0.8383403,-1.4994563,22.1304,69.0727
                    2242.681,-34.970929,-36.751887,-36.648419,-30.367204,-28.722850,-34.664247,-4.594354,-6.241527,244.482061,-0.8360421,2.5563945,1.1288625,22.1374,152.707
                    2252.064,-14.237652,-19.930856,-20.425935,-23.662864,-30.990040,-22.638341,-30.116083,25.146087,252.990696,2.7440566,-1.7450478,0.2946926,22.1302,30.3664
                    2260.265,0.805230,8.250534,0.403053,-3.270634,-2.725592,-5.903517,-23.939540,-26.737234,275.122246,-1.8525325,-1.8754390,-0.7494133,22.1357,160.73
                    2271.812,36.789179,33.026002,33.881798,26.533335,26.950750,35.022944,3.950402,8.819078,310.089969,2.6327668,-2.3552961,2.5641971,22.1378,152.28
                    2279.494,13.290577,14.211996,18.789653,22.708763,20.113248,17.203798,9.541226,14.536871,295.360116,-1.1865125,1.3298743,-2.0840591,22.0764,43.2296
                    2290.270,-24.506124,-20.328675,-20.147642,-25.165051,-26.948186,-28.618080,-8.937362,0.914295,253.815311,-1.4058057,-1.8157242,2.1616493,22.1337,212.208
                    2298.974,12.602364,17.882218,23.696839,20.149603,12.364168,12.283013,0.819745,28.632249,293.028238,-1.7026436,-1.8357100,-1.7498075,22.1482,92.6769
                    2307.516,40.405518,34.266306,35.438944,34.043243,32.691131,38.161816,-5.885722,13.562556,313.659926,2.4034994,-0.2900231,1.7031330,22.1381,137.71
                    2319.200,2.384197,6.802122,6.280269,3.705099,6.751851,4.150601,10.687446,-13.110931,282.721378,-1.3254684,-0.7668488,0.4569917,22.1408,18.7538
                    2326.634,-10.846195,-7.788974,-3.929180,-9.572402,-16.372559,-12.996880,-3.412464,25.550326,266.622913,-0.3302063,-2.5150956,-0.9551081,22.1525,238.375
                    2336.535,17.186733,18.047335,20.649087,21.164220,14.068608,13.502081,-16.776055,22.022076,294.103024,-0.6205734,-0.3105101,-0.9789000,22.1246,186.486
                    2343.983,32.003599,37.924493,32.908712,32.349912,32.465737,28.859972,-14.183781,-18.623600,309.879808,-1.7241874,-0.5660799,-1.8851760,22.1285,107.248
                    2354.298,14.614448,20.538286,21.675196,14.610166,10.567792,12.265706,-2.451704,9.609683,293.814167,-1.1041309,-2.9574057,-0.7328530,22.1364,169.134
                    2365.731,-18.682461,-11.497503,-13.878843,-17.125022,-13.985602,-18.150511,5.816865,-20.511468,261.781825,-2.2089515,-1.1654522,-0.0148165,22.1169,221.783
                    2376.721,-26.098668,-32.562831,-36.154260,-29.080029,-29.420981,-28.755963,-20.453542,-2.959966,247.023523,1.8379368,2.2860578,-1.3634321,22.0846,21.4843
                    2385.833,-14.543317,-11.543081,-16.070692,-16.164398,-11.442491,-11.815958,8.539867,-24.095464,263.267509,-0.4047677,0.0327455,-2.6035311,22.1309,247.756
                    2394.309,4.635725,-0.845461,-4.829990,-7.308164,-7.953933,-2.453474,-23.941696,-0.767803,273.926823,2.3273545,-1.1056411,2.0703821,22.0794,141.756
                    2404.352,44.299506,39.251844,33.077597,35.839288,36.559152,41.606300,-17.162980,-9.840471,315.858410,2.7126701,0.5341262,-2.8262673,22.1279,222.098
                    2416.534,1.383346,-5.827283,-5.411372,0.479733,1.881997,3.666801,1.950957,3.611486,277.635592,2.0225463,2.2922102,-0.6324126,22.1134,55.1362
                    2427.109,-20.500065,-9.698053,-12.367681,-18.829627,-13.904933,-16.488684,21.475329,-26.570866,260.465698,-2.7473282,-2.2164272,-1.8242152,22.0877,197.524
                    2434.556,-20.628365,-26.649284,-28.400816,-24.476633,-23.104606,-18.227282,2.415880,-0.154769,254.656175,2.5002461,1.2170942,-2.8275690,22.0941,55.0059
                    2444.219,-20.501293,-22.697986,-22.166271,-27.574454,-31.343329,-22.073779,-2.042675,17.808317,253.212603,2.3640430,-2.5627773,-1.8516726,22.1082,244.367
                    2456.307,35.446146,39.920855,43.514759,38.807032,38.315533,40.498209,23.853956,8.183980,316.339366,-0.8612734,-1.7714969,-2.1006945,22.0578,109.811
                    2466.876,-15.706611,-12.865980,-11.766698,-8.616424,-4.759954,-12.623287,10.780300,-13.512817,266.601836,-2.1123304,1.5816359,1.4780522,22.0889,234.347
                    2477.526,-28.097122,-28.047025,-28.196913,-27.119044,-27.335264,-28.387283,-2.679798,-0.451815,250.442220,-0.2122001,0.3636715,-0.2831760,22.0448,51.8891
                    2489.700,42.347612,35.878515,36.581540,39.276016,36.115050,37.047377,-22.318007,14.032941,314.655442,1.2404768,1.1876043,2.4428740,22.0938,6.65647
                    2501.694,-17.753811,-18.160282,-18.996191,-10.340041,-15.856636,-20.923030,-26.094908,8.153866,259.621635,-0.8298018,2.4327427,-3.1877392,22.0271,25.5008
                    2509.180,-20.715294,-20.646477,-16.203340,-11.083622,-8.698570,-16.268345,14.710899,0.031568,262.222869,-1.5930741,2.5895430,1.9691832,22.0561,168.161
                    2520.931,21.341600,22.457240,19.574446,17.168873,18.257861,21.262977,0.523899,-8.239347,298.164240,0.5964704,-1.1172888,-1.8746277,22.0368,46.2816
                    2529.842,-14.906483,-11.445607,-6.647642,-8.977856,-17.746354,-19.476789,-15.733503,28.567776,262.820319,-1.6979926,-1.0977705,0.3549363,21.9953,132.468
                    2540.984,8.691909,12.353403,9.613915,6.336305,2.565915,1.365574,-25.715685,-0.723430,283.713900,-1.1421560,-1.6585211,0.5806098,22.0387,177.124
                    2551.478,31.434855,41.259952,38.451697,32.320784,31.293273,29.072035,-4.510284,-12.326960,311.911008,-2.4952047,-2.6282725,-1.5828274,22.0157,175.996
                    2561.918,-9.863152,-3.328464,0.341675,-6.496678,-9.079283,-10.939884,5.197926,9.382052,271.483469,-2.0225367,-2.2667748,1.8265232,22.0497,97.4613
                    2570.501,-35.867885,-27.358979,-35.913948,-36.914109,-37.283042,-41.750191,-25.894109,-27.522102,239.294514,-2.1067134,-0.8961906,-2.9649237,22.0285,90.7768
                    2576.850,-41.878677,-31.983840,-32.873241,-38.310257,-34.552633,-38.462344,19.195564,-19.826153,240.316365,-2.8418065,-1.8368750,-0.7081293,22.0196,65.6695
                    2588.231,5.477729,4.476215,4.480489,-2.871242,-4.402422,4.413543,3.414636,10.228323,279.984800,2.0920739,-2.9692003,-0.7471361,22.0605,147.678
                    2595.774,8.569360,11.821651,16.162850,10.532832,1.838527,3.884560,-12.766117,30.023364,284.821160,-0.7812120,-2.4114714,0.1160061,21.9841,217.758
                    2606.311,-33.716959,-36.766376,-34.103101,-30.834043,-30.402306,-31.153480,7.166596,6.996081,245.269668,0.4490825,1.4912964,0.2823962,21.9819,168.625
                    2614.085,-15.243979,-20.814288,-24.267268,-14.873114,-16.374861,-17.333334,-22.347158,-1.460002,259.028462,1.3936209,2.9730555,-2.8528860,21.9745,79.4941
                    2622.834,-28.320900,-25.046763,-23.903299,-27.229402,-24.353685,-23.148926,23.561445,-5.226322,251.714693,-0.4810570,-1.0379086,-1.3283181,22.0129,222.244
                    2633.677,16.717677,19.049512,20.374151,22.413058,20.164095,17.590042,-0.723979,5.235831,297.611940,-1.1828705,0.5039157,-1.9439192,22.0385,185.158
                    2642.682,10.187425,12.202204,10.643983,11.875012,18.316819,14.396062,16.282345,-22.852668,289.564036,-0.8971500,0.8138431,0.3638283,21.9724,214.541
                    2653.025,-21.538958,-18.150432,-18.208647,-17.892263,-11.631084,-17.326918,18.606244,-20.712334,259.176290,-1.5439043,0.5623340,1.6067840,21.9987,217.681
                    2662.202,7.338359,4.114835,-0.335088,-3.508055,1.262132,8.736104,8.141257,-14.954466,280.618582,2.6891709,-1.1893807,-1.2915566,21.9913,145.84
                    2672.921,-26.137373,-27.242532,-27.965847,-24.611962,-16.605131,-18.938484,25.382763,-21.131163,252.377745,0.1229537,1.7896457,-0.1492741,21.9581,213.192
                    2682.270,30.398867,28.503080,29.694349,29.841581,25.867543,26.621521,-14.995189,14.032335,305.900588,0.3445734,-0.0478492,0.6962470,21.9656,238.011
                    2693.783,-24.606939,-23.506769,-14.675019,-10.099744,-11.298017,-17.595672,23.996774,19.003929,259.333068,-1.9698279,2.3372677,0.2723006,21.9453,81.883
                    2704.476,-26.753791,-29.110704,-36.105230,-42.046549,-38.546797,-30.529765,-8.515343,-17.989975,243.599434,2.7251376,-2.4866976,0.0038134,21.9186,219.845
                    2715.761,34.183611,38.464404,36.748718,30.600684,29.744938,31.313665,-4.760283,-3.898725,311.748990,-0.5303639,-2.4903831,0.0360798,21.958,6.81375
                    2726.965,6.435810,8.373163,7.614085,5.503288,11.867067,9.363472,16.795886,-19.785833,285.030094,-0.4775730,-0.3953321,2.2414392,21.9185,238.349
                    2737.613,-1.026611,4.548569,6.208880,6.963625,-2.785228,-7.012606,-27.630240,20.477400,276.876338,-2.3137691,-0.6829421,-2.1456294,21.9424,147.49
                    2746.161,7.109396,8.512621,6.652551,5.888521,6.666118,5.568420,-5.225992,-7.911092,284.856869,-0.4153675,-0.3513551,0.1855523,21.9438,83.3811
                    2752.906,8.324629,7.079116,13.842586,18.347391,15.608341,10.539613,5.544889,20.092531,289.656509,-1.1599483,2.2401112,1.4097730,21.9499,32.8635
                    2762.662,-20.679372,-17.234359,-16.196341,-14.961001,-21.742185,-25.081794,-20.987209,14.106733,257.601832,-1.6419028,-0.1661403,-1.4609192,21.9298,163.91
                    2771.767,24.087894,24.554445,26.522388,27.566710,26.467129,22.776840,-4.664238,4.547204,303.538386,-1.0417041,0.6377831,1.8015372,21.9392,157.785
                    2781.958,-24.294398,-26.394522,-20.619125,-20.884390,-22.386228,-17.207048,26.279390,22.095466,253.749671,0.9827651,-0.2939336,-2.8638097,21.936,141.011
                    2791.488,0.083923,1.814176,8.000332,15.943731,8.843346,0.614311,-8.354776,24.967463,282.690729,-2.6276665,2.6185387,-1.6306309,21.9086,28.1754
                    2802.870,32.977191,25.116523,28.058456,31.950987,30.408836,37.595017,11.119939,20.422418,308.099613,2.9639740,1.0144734,-3.2557490,21.906,35.9903
                    2813.164,-33.433767,-29.335896,-21.378969,-24.508360,-28.866390,-30.382653,16.369970,25.504790,248.355818,-1.6895785,-0.8499100,0.2866945,21.9123,44.4749
                    2824.379,5.050432,-0.499608,2.469021,9.521608,5.286040,3.184548,-15.351246,19.433973,281.157077,0.4507140,2.6237754,0.3453791,21.9316,126.835
                    2834.452,40.077723,38.072039,34.162894,28.974198,27.261052,31.650224,-26.030658,-1.042555,310.186876,1.2242111,-2.1722309,2.3680104,21.9094,73.8417
                    2846.822,-34.172552,-31.938883,-27.208620,-28.761400,-32.266574,-30.046465,15.639738,19.638055,246.161884,-0.5151266,-0.9906484,-2.9561658,21.9737,28.7521
                    2856.649,-20.769637,-21.947230,-23.177962,-31.956953,-26.720268,-18.993649,19.352613,-9.259787,253.367079,2.3992481,-2.9415700,1.7703384,21.9633,119.789
                    2866.646,13.832333,6.675870,1.000382,6.859301,11.800787,16.255323,-0.125232,-17.736075,286.967174,2.9827155,2.1380323,-3.1572724,21.9201,77.6803
                    2877.047,-26.249751,-17.913997,-23.620207,-26.999640,-28.474005,-30.933080,-18.023830,-17.003358,251.245623,-1.9397869,-1.8092202,-2.4993327,21.9372,78.5292
                    2887.056,-21.271687,-22.145508,-27.763534,-25.069755,-24.141087,-23.096442,-13.582996,-14.165016,253.518341,0.8889008,0.6238043,-2.9033926,21.9298,28.8051
                    2898.298,17.701076,11.077839,11.999608,18.486913,23.104946,24.192281,18.067741,-3.663062,295.336640,1.7680901,2.7750387,-1.1049294,21.9264,203.632
                    2907.882,33.561643,30.083217,26.672923,31.250358,31.024969,31.401672,-15.782344,-5.093701,308.386797,1.1047328,1.3663194,-1.5982468,21.8958,45.0585
                    2916.894,39.516341,37.620443,43.197416,42.424799,41.424360,42.731611,15.169276,17.630054,318.298710,0.5135656,0.2226938,1.0042929,21.9071,71.5154
                    2930.206,-16.854479,-22.113269,-27.310489,-23.786844,-15.829313,-14.349659,6.239374,-26.648442,256.668763,2.0531174,1.5207502,0.0319565,21.9484,215.143
                    2938.980,-32.140938,-28.267348,-26.945901,-30.879135,-33.137174,-36.147127,-9.193837,4.098316,246.789529,-1.7205477,-1.2764671,2.6837512,21.9653,221.522
                    2947.641,-33.860707,-39.855716,-41.813036,-41.567445,-39.567620,-33.952210,-0.698339,-1.673089,239.870201,2.7090982,0.0951409,-0.0814510,21.9199,84.1842
                    2958.121,-12.589504,-13.805508,-14.333968,-17.489264,-20.839335,-15.261820,-8.756976,11.210464,262.143500,1.4325783,-1.6538344,-1.3855228,21.9229,60.566
                    2967.102,5.610170,10.182678,11.668401,10.220749,3.542019,-2.036215,-27.477566,12.639070,282.836440,-2.7728095,-0.6401213,2.0856647,21.9514,64.8913
                    2978.659,27.935438,26.491068,29.615374,26.064815,29.185130,31.957979,22.524560,2.742916,305.733576,1.1103962,-0.7021438,1.7904190,21.9596,236.429
                    2985.574,21.505713,29.375827,31.797375,26.145998,20.172724,19.332586,-4.212303,14.217555,302.541373,-2.1889725,-2.5944740,-1.4851689,21.9773,20.6413
                    2994.869,-24.977152,-17.928081,-23.210787,-27.346618,-27.875471,-27.604934,-9.457531,-15.611680,252.698565,-1.1162536,-2.0190426,-3.1737127,21.9758,205.185
                    3008.005,40.040776,42.123810,38.649889,46.396448,44.287652,35.149383,-29.511191,-10.581954,317.299137,-2.2623029,2.4839273,-0.9101529,21.9553,209.074
                    3019.549,-8.109529,-8.059673,-4.309260,-12.796318,-16.367668,-10.893320,0.936880,21.040402,267.219500,0.9170521,-2.7420065,2.5144586,21.9928,209.935
                    3027.275,-30.486638,-31.249062,-27.773137,-23.680411,-30.457326,-34.373139,-20.139891,22.174043,246.709757,-1.1234085,1.3528486,0.3122154,21.9576,121.009
                    3037.329,2.488623,-5.684673,-7.931341,-3.641845,-1.439448,-0.191997,-13.538770,-4.377158,275.110077,2.1279499,1.7561139,2.2902709,21.9931,177.501
                    3047.053,-28.639549,-25.791338,-18.469195,-20.152278,-23.458255,-22.537135,24.576302,23.973926,252.565364,-1.0623614,-0.7438756,-2.1922772,21.9673,98.0087
                    3057.538,29.999795,31.345002,36.530467,32.247091,30.042645,31.282946,11.569382,17.478302,309.269359,-0.2305894,-1.1653402,1.3402989,22.0076,122.098
                    3068.896,-19.908438,-24.728678,-27.656891,-21.112455,-12.428709,-16.996460,7.059540,-27.104408,256.106593,0.6574946,2.7942315,2.4329940,22.0346,106.188
                    3078.978,-28.606507,-34.215119,-29.298774,-27.787311,-28.432962,-24.878276,13.905565,19.263949,248.235537,1.8012336,0.9252880,0.2780371,22.0315,57.5642
                    3088.591,-21.826915,-18.804767,-11.486259,-17.927787,-23.208032,-20.305630,13.795021,29.789401,257.067128,-0.5121400,-2.2231333,0.2363920,22.0396,23.3017
                    3097.857,32.658331,39.723349,35.636144,28.174483,31.100997,34.331377,12.252898,-19.332509,310.744562,-0.6797838,-2.8895715,-2.9224482,22.0476,156.304
                    3108.430,-22.524619,-32.497127,-30.291304,-25.002656,-25.716110,-21.906045,-2.933769,16.032109,251.421569,2.8981574,2.1977745,0.6389298,22.0463,186.234
                    3119.632,20.636302,25.283584,31.573485,26.158479,21.820177,25.345194,22.402982,24.395841,301.033337,-0.9324475,-2.4177373,-2.8107562,22.0614,193.984
                    3129.507,5.979021,9.882163,15.278535,10.749360,10.597037,10.422825,23.916851,10.546232,287.336064,-1.0443563,-1.2384711,0.4963673,22.0667,35.2611
                    3140.005,-21.991718,-24.991304,-28.520400,-34.246300,-30.424167,-22.929402,3.779472,-10.483253,250.853549,2.6383705,-2.0996572,0.8778700,22.0973,103.43
                    3148.175,-6.267588,0.398725,3.173956,2.113593,6.864725,-1.154951,24.257228,-14.203337,277.443796,-2.8747489,0.1913927,1.9826637,22.0939,74.711
                    3158.572,-29.922801,-32.181895,-27.058425,-27.566536,-30.010573,-27.433848,10.794411,21.184866,248.079135,0.7590924,-0.0006948,-0.0670968,22.0875,180.566
                    3167.080,-4.194762,-5.510100,-5.241087,-3.465952,-7.263090,-5.705654,-10.442711,11.561128,272.530557,0.5758547,0.1332035,-2.1266546,22.1095,56.7135
                    3177.637,38.309574,45.883073,45.268235,39.281904,34.822401,31.067891,-21.149674,1.624665,316.430142,-2.7642544,-2.4490825,1.8581754,22.14,26.0908
                    3190.294,-33.752283,-38.756683,-36.551979,-36.959316,-33.414973,-26.998190,26.895984,4.594838,242.294362,2.4309764,0.1510537,-1.1726411,22.1336,33.6488
                    3200.233,-19.718919,-24.592866,-16.999260,-16.270372,-18.917269,-17.622118,10.292042,28.219464,257.318529,1.0489102,1.1367757,2.4032300,22.187,4.48017
                    3208.109,-5.307168,-1.507390,-5.705130,-6.571312,-4.157835,-8.131976,-9.755685,-20.808964,271.937349,-1.4112875,-0.4591571,0.7380734,22.1824,46.7497
                    3216.681,33.614351,35.178635,38.467653,36.365477,32.697222,30.430895,-8.224266,13.966635,312.173118,-1.1753027,-0.4655492,2.4063496,22.1542,62.8326
                    3224.122,34.321666,34.385235,34.146789,28.589952,26.702513,35.303338,7.125446,9.585658,310.177491,1.7254948,-2.6402335,-3.2470774,22.1834,40.4656
                    3237.285,-21.895601,-25.495658,-30.120084,-25.290071,-25.641157,-24.048344,-17.349848,-6.634174,252.090644,1.5575011,1.3105480,-2.8429616,22.1877,116.12
                    3248.123,4.382574,10.642943,15.013131,9.877606,11.829785,8.283875,23.970377,-0.632892,287.051279,-2.0011159,-1.3088379,2.0278799,22.2224,85.2655
                    3256.074,9.763184,15.045263,7.715740,12.833060,13.474982,4.430641,-28.748841,-28.134646,285.352412,-2.5916267,1.5068306,-1.4973083,22.2436,22.8158
                    3263.181,23.070837,17.937262,17.526558,25.407560,21.649447,18.930965,-26.187561,9.557431,297.401290,0.4279457,2.6337745,-0.2194478,22.2437,96.0235
                    3273.010,-22.607655,-29.513637,-32.553956,-26.338773,-17.610319,-14.763844,22.495555,-21.239133,252.310058,2.4240808,2.7603286,-2.1584678,22.2802,42.7091
                    3286.814,35.086322,39.052014,45.857041,37.918395,34.123719,35.924142,14.252137,23.699575,314.640581,-0.7665056,-2.4207997,1.7728861,22.2913,196.948
                    3297.232,15.087863,21.150235,17.251593,11.545739,18.194645,19.824326,23.441163,-27.843406,292.612919,-0.7156015,-1.8752576,-2.1024296,22.3035,233.296
                    3307.880,-26.713912,-21.376952,-18.238070,-17.270067,-25.299427,-28.598582,-11.978974,20.763493,254.095363,-2.1525693,-0.5142527,-3.0241347,22.3082,39.0123
                    3320.590,31.638722,34.396784,31.420510,31.187140,29.229806,29.581985,-11.271615,-4.075865,309.195137,-0.3184241,-0.6324336,-2.9540085,22.3273,127.91
                    3330.755,23.781349,22.381197,17.350533,17.150132,24.998267,24.800090,5.970149,-29.805823,298.056148,0.8594247,0.0651170,1.4146030,22.3435,90.0346
                    3340.904,-21.838696,-24.716909,-21.521018,-19.353139,-17.327269,-17.634667,15.613000,4.622703,257.351802,0.5837678,1.2686917,0.7155035,22.3537,144.451
                    3350.933,13.682211,6.453912,9.007175,14.149051,12.464340,16.396134,3.211302,17.374133,289.651266,2.2541554,1.6983661,-1.9505346,22.3375,25.6204
                    3361.710,44.421971,45.154183,41.317266,40.600553,40.303886,37.518626,-24.875370,-10.880594,318.258407,-0.8585803,-0.4783734,2.3654180,22.4007,122.489
                    3368.918,35.491147,31.208367,34.295527,33.462121,32.232903,38.162893,10.919762,16.937270,311.586422,2.0226595,-0.3253183,-1.0152500,22.3775,38.9041
                    3377.871,10.791640,9.845251,14.926094,5.368161,3.081281,10.816514,13.504067,23.199265,285.855743,1.7516808,-2.9633823,2.2860376,22.3919,18.9955
                    3387.703,33.492423,32.921707,24.786280,18.499554,21.144105,28.315807,-14.436120,-20.598203,303.489085,2.1841221,-2.7497563,-0.5848346,22.4136,30.9251
                    3400.753,-34.164728,-40.163467,-36.703557,-32.176518,-37.908738,-35.597473,-12.019647,27.127610,240.296049,1.5021919,1.3376394,-0.9765432,22.4444,118.194
                    3413.472,32.396127,30.796891,32.710457,29.874353,27.137033,30.201842,-4.711942,14.159895,308.345718,0.8269864,-0.9702900,1.0458163,22.4962,217.951
                    3423.052,10.165346,7.510504,8.630365,15.273049,10.240505,6.995990,-21.511636,14.212177,286.680972,-0.2766445,2.0822713,-0.9151881,22.4849,68.9251
                    3431.067,34.760984,34.864880,40.637626,45.285851,38.811403,36.182592,-1.757066,27.194898,315.106493,-1.0484182,1.2529952,-2.2388395,22.4953,127.576
                    3440.414,43.303580,34.869197,35.231501,37.448418,33.555825,36.846725,-26.381991,17.724103,312.971802,2.1155622,0.9834743,2.5290919,22.502,159.689
                    3451.602,17.083138,25.661102,25.938321,19.542398,17.796852,15.918049,1.848450,-2.120332,298.621429,-2.3406488,-2.5414119,-0.5024821,22.4929,233.85
                    3461.577,9.133962,15.885730,11.746980,13.638461,10.756629,3.150719,-27.775598,-12.465406,287.025403,-2.9126456,0.1688569,-1.1796353,22.5172,13.8698
                    3472.566,42.021499,41.864842,37.494979,36.994388,44.211681,43.759466,8.585383,-27.869966,317.548880,0.4751151,-0.0098669,0.7613567,22.5719,116.057
                    3483.232,-11.889447,-20.070843,-15.796713,-11.837161,-16.450040,-13.589074,-10.414540,28.217991,261.417620,2.0161694,1.6833696,1.0698740,22.5885,156.673
                    3494.087,23.830480,27.324532,27.198987,26.851274,31.119130,26.296931,11.980292,-16.077386,304.548420,-1.5386893,0.1895945,1.3019735,22.591,105.252
                    3504.497,-1.494976,-4.530833,-0.690770,1.662129,-1.782358,-2.317026,-5.107718,18.970014,275.962070,0.2422104,1.0660085,0.9080005,22.5679,70.9061
                    3513.212,36.032794,40.100186,38.327260,34.956277,32.812192,35.263689,-2.682977,-0.221291,314.480534,-0.3040812,-1.8053966,-3.2196573,22.5752,179.227
                    3526.383,-30.557135,-30.153076,-33.879040,-37.266792,-38.478687,-37.526978,-22.834849,-5.516671,242.464793,0.0812209,-1.5288969,1.6996596,22.6432,181.586
                    3536.650,-36.448662,-35.305562,-34.081816,-28.260424,-28.712466,-38.389372,-11.961004,-3.089322,244.410528,-2.5262382,2.4124392,2.2922792,22.6745,169.077
                    3547.538,-19.802895,-16.945529,-11.068446,-5.917142,-9.328032,-15.061993,11.274309,16.471722,264.391866,-2.3369433,1.7582791,-2.4042463,22.6517,209.15
                    3556.397,7.353222,14.170128,16.370568,16.014861,15.788228,11.225551,14.209939,-1.774709,291.327668,-2.6792657,-0.1367894,-2.0586427,22.6776,242.706
                    3567.915,39.764135,35.698846,29.480030,33.358950,36.587806,37.468790,-14.700438,-19.321791,312.451401,1.5490432,1.2474715,-0.8875896,22.6685,167.709
                    3576.840,26.242452,20.655704,26.435626,25.189145,24.985165,30.576317,20.127664,21.484506,302.114957,2.2923936,0.1152743,0.8947141,22.6594,139.146
                    3585.329,34.751593,33.103910,32.645218,26.848573,27.714360,33.220651,2.057634,1.537491,309.672628,1.6515645,-1.9968287,1.5485745,22.7243,33.8045
                    3595.280,36.260210,32.654946,37.605733,30.839652,27.955079,39.985583,21.155117,28.729076,309.752624,2.9647033,-2.7670455,-1.8828099,22.727,45.0721
                    3602.928,42.292689,46.766734,39.133056,36.367506,37.422279,38.322377,-15.861899,-23.074364,316.642767,-0.2114529,-1.4654175,-2.6954104,22.7429,216.257
                    3614.251,-13.628266,-18.340280,-20.424079,-15.300682,-12.547012,-15.262106,-10.441720,-10.066635,261.911765,0.5774067,2.0574214,1.9608715,22.7678,18.9369
                    3623.627,-17.759144,-13.735481,-14.273476,-13.507113,-12.690884,-16.245843,3.914649,-8.167280,263.427358,-1.5845850,0.2434023,-1.4141758,22.7682,189.086
                    3633.345,37.703118,42.687047,42.748080,40.525980,33.281043,31.158669,-25.249059,12.678656,314.616921,-1.7359339,-1.4712152,-0.7854958,22.815,181.43
                    3642.969,-9.214339,-11.576734,-19.380355,-19.167980,-19.034810,-15.622341,-27.787933,-14.947476,260.489686,1.7745153,-0.4957712,-1.3818492,22.829,93.2315
                    3653.298,-7.987943,-3.207250,-9.925390,-4.420224,-3.614435,-12.881698,-27.119599,-26.847377,268.152422,-2.5851559,1.6930390,-1.1972023,22.8367,37.1361
                    3660.170,-8.999574,-15.890139,-17.611137,-10.794659,-7.330882,-4.022597,9.209988,-5.563451,267.208096,2.3329212,2.5062975,-3.2350327,22.7672,95.1678
                    3668.817,-28.066523,-28.805972,-23.260492,-28.984253,-32.134125,-24.103340,21.019949,26.444345,248.279997,1.4271615,-2.3157102,-1.7272644,22.8548,72.1195
                    3682.408,34.481874,42.142795,52.125506,46.046297,40.752752,36.696819,17.965438,28.299780,317.898198,-2.9847378,-1.4914400,2.0733537,22.8242,150.103
                    3691.735,30.592907,32.412088,25.809771,20.217640,23.230999,27.893077,-5.731312,-21.064683,303.981369,1.0721028,-2.3521951,-1.1060485,22.7947,158.721
                    3701.347,-38.513247,-34.989104,-39.989533,-35.021836,-33.812149,-43.115585,-23.617153,-22.975097,238.390508,-2.5588628,1.5921724,0.5072128,22.8275,27.2812
                    3709.027,-25.773601,-21.693407,-28.519033,-29.746658,-27.504337,-30.512614,-17.944743,-26.014856,248.862208,-1.1244980,-0.7897448,-0.0544105,22.8279,159.417
                    3720.011,34.464608,39.259439,42.532571,46.165440,38.654716,32.404453,-14.971347,18.287884,315.995091,-2.6772819,0.6895718,-2.2844376,22.8534,196.93
                    3730.487,5.884635,13.951434,12.957659,6.970659,3.730648,0.434710,-14.712054,-2.157338,285.158867,-2.5973336,-2.4856441,0.9701809,22.8652,121.341
                    3737.544,-6.661422,-3.922572,-5.279415,-2.479092,0.932671,-3.253300,9.286881,-15.907579,274.134285,-1.3378950,1.1874695,-1.5254926,22.852,90.9633
                    3747.591,-3.197261,-3.707748,-4.510514,1.566874,-2.833737,-7.393323,-25.287967,5.941101,273.508351,-0.8824517,1.7799507,-1.1823505,22.8588,230.389
                    3757.799,-12.568648,-16.693509,-12.718670,-15.200385,-19.335363,-11.930192,4.515496,26.742498,261.982846,2.1771422,-1.1383104,-0.9983196,22.8761,63.3661
                    3767.860,-8.832923,-14.757370,-10.204814,-12.422686,-14.037336,-6.036730,13.937759,23.729135,265.638158,2.7920920,-0.6403374,-0.1466501,22.8993,71.657
                    3776.117,28.596447,25.522515,30.814021,22.487659,19.976758,28.543880,11.807316,26.030262,302.509198,2.3700130,-2.4533854,2.3343808,22.9069,113.647
                    3785.523,-35.405825,-37.556118,-34.270654,-33.915549,-32.985840,-28.124707,26.142478,10.435339,242.835594,1.1106475,0.0460163,-3.0953124,22.8794,210.543
                    3797.124,31.634250,33.952037,33.871596,34.813037,31.440550,28.284376,-15.193991,4.150779,310.121594,-1.2890681,0.0690498,-0.3279917,22.91,229.021
                    3809.365,-7.666107,-13.039107,-13.991936,-14.133329,-9.395149,-2.426609,19.998337,-5.388818,267.279730,2.8039182,0.1348461,-1.6106079,22.9098,0.947459
                    3820.126,24.523600,17.726578,14.446955,19.859297,28.150558,29.083441,12.692191,-22.469397,299.186021,2.1983226,2.3995164,0.1996543,22.9345,124.272
                    3831.704,-20.626070,-23.961267,-22.199958,-29.618694,-29.733961,-20.067595,11.735842,13.081642,253.271019,2.8189099,-2.5703240,0.7069755,22.9126,192.823
                    3844.668,26.116439,31.118982,30.621132,33.788794,37.611804,30.164329,12.146904,-18.610067,308.826533,-2.5551211,1.4439419,-0.9789149,22.9314,6.93635
                    3853.340,34.691054,34.788968,33.040289,27.999233,34.420202,40.425511,27.830866,-15.582528,310.351516,1.4931534,-1.5735390,-1.3126010,22.9321,239.021
                    3866.023,-27.125046,-31.615809,-26.570191,-28.764895,-28.619588,-21.359503,25.339296,19.370566,248.775990,2.2885400,-0.5738998,-0.7963012,22.9389,76.7434
                    3877.925,-1.948387,-0.850908,9.152011,13.651020,9.193481,1.012592,9.404697,28.093788,281.428118,-2.4985879,2.5414227,2.0974295,22.9244,123.348
                    3886.872,38.173774,40.803764,35.473007,33.175298,37.300198,37.337662,-1.359863,-24.324186,314.102021,-0.1378474,-0.9315480,-0.6155326,22.9008,206.046
                    3897.177,13.247570,13.043914,19.152367,27.399156,22.162294,15.227254,-2.473390,22.534904,295.569935,-1.8974694,2.9424389,-1.3199047,22.9353,58.0612
                    3906.460,10.468505,15.990751,14.139724,9.988944,16.885853,15.114417,23.702662,-25.448736,289.481052,-1.1850074,-1.1932566,0.0961136,22.9484,209.514
                    3917.003,-18.607697,-20.327524,-18.234477,-18.302727,-12.290749,-13.159113,24.786736,-8.440862,259.989046,0.6171339,0.6637562,2.2317478,22.9101,129.097
                    3927.976,13.912685,21.501747,19.444463,15.954526,13.956273,12.922935,-3.399016,-5.847520,294.432875,-1.8017007,-1.7838193,-3.1049127,22.9824,148.468
                    3938.179,-10.332009,-10.718122,-12.791577,-13.377122,-18.471162,-15.522433,-22.748673,9.368096,263.450035,0.8242811,-0.9884555,-2.0523738,22.9542,166.774
                    3948.289,32.939617,35.587612,33.039416,36.404820,33.293371,28.177902,-24.432619,-3.831885,310.250310,-1.5882019,0.7874430,-1.0806775,22.9343,31.5995
                    3958.242,36.007092,34.475807,30.099008,28.035309,30.543843,36.992640,3.403980,-11.311195,310.655518,1.9951233,-1.0077257,-2.9738372,22.9262,17.9009
                    3970.271,-22.725509,-19.452134,-19.803155,-16.264004,-21.077535,-26.960259,-22.459088,4.616726,256.123176,-2.0508346,0.8428089,-1.0903361,22.9217,192.891
                    3979.726,-41.247038,-38.961721,-34.775485,-31.173348,-30.261508,-39.110032,7.528603,0.625575,242.216864,-2.4471372,1.9450721,2.5324399,22.9557,26.4274
                    3987.969,-27.614067,-30.811398,-30.939151,-37.829371,-39.757712,-29.730914,-0.856637,13.073458,245.151904,2.8376624,-2.7701734,-0.2367095,22.8861,103.46
                    3997.441,2.527537,11.687518,15.832396,11.500991,2.786167,0.795046,-5.295458,23.144811,284.561295,-2.8595437,-2.4706665,-2.8179711,22.9415,80.0936
                    4007.684,-17.162535,-10.253150,-14.537945,-15.450883,-15.659257,-22.056913,-18.781107,-18.391037,260.971930,-2.7112604,-0.6671359,0.1746111,22.9389,77.6473
                    4017.814,-39.899807,-38.324368,-35.009371,-29.945773,-38.164319,-43.170874,-20.822747,22.905884,238.808671,-1.7401489,1.2304486,-1.7381540,22.9483,19.5858
                    4027.121,-4.123032,-6.733963,-4.311623,-5.691454,-4.898069,0.586778,19.231006,9.305829,273.117951,1.5841848,-0.4782197,-1.6692483,22.8818,214.292
                    4035.804,16.126161,21.065245,28.081620,24.851524,21.807880,21.286256,23.346813,20.236130,298.456324,-1.7167297,-1.1379462,-1.3439174,22.8671,166.036
                    4046.806,-5.215859,-2.009436,-8.116775,-13.392727,-12.623496,-11.502234,-18.978625,-17.618370,268.057061,-0.1885049,-2.3656708,0.6563844,22.9145,131.643
                    4058.517,31.943589,24.984843,21.042842,25.682391,27.217556,26.813265,-23.783337,-8.754148,303.176352,1.4382218,1.6824962,2.3359260,22.8879,171.572
                    4067.298,6.098524,9.749735,9.876646,4.815353,4.346289,4.310076,-0.402873,-0.957968,284.840157,-0.7969049,-1.8382105,1.1400471,22.9158,175.607
                    4076.035,-24.768879,-22.142428,-24.574210,-18.366094,-15.819395,-25.383044,-8.916809,-19.773410,255.444583,-2.4338923,2.3441264,0.4134179,22.9346,165.197
                    4087.742,21.863948,17.040817,17.088344,17.486372,22.120075,26.365954,17.991217,-5.026657,297.908398,2.1767847,0.4927354,-0.0917584,22.8792,65.3222
                    4099.612,-11.807848,-10.876435,-10.411202,-18.936089,-15.316643,-7.886185,25.726825,-2.954480,264.330116,1.5674950,-2.9230619,-0.1541636,22.9302,182.567
                    4108.444,13.559579,15.654056,19.010594,24.139852,23.503784,13.226905,-4.289757,1.262354,296.406665,-2.8886510,2.3600571,2.5854602,22.8752,175.182
                    4115.198,7.283234,3.382382,7.036169,13.548032,17.908119,16.076853,27.595902,-0.134071,287.542021,0.3872772,2.9548318,-0.9871786,22.8526,39.5201
                    4122.231,4.316041,5.427152,14.489243,18.701106,14.061190,8.969342,13.878327,28.327025,287.169001,-1.9148683,1.8132566,-0.5142433,22.8474,233.852
                    4133.359,-34.402607,-28.422507,-31.688327,-33.044806,-35.760082,-41.157313,-25.513393,-8.691527,242.663537,-2.4824219,-0.9191343,0.5377492,22.8468,29.6429
                    4145.281,5.064104,-2.229352,-2.257250,2.315474,7.779047,11.501582,19.921475,-5.766612,281.079437,2.5437522,2.0495418,-1.1648431,22.8422,203.966
                    4155.107,-8.362212,-11.264245,-19.213580,-25.142453,-24.532253,-17.787676,-29.704482,-13.868878,258.242394,2.2471309,-2.7161720,1.6590095,22.8639,28.8695
                    4165.278,32.389855,25.350855,25.664597,25.737308,23.707140,29.406564,-11.384030,13.878842,304.666602,2.6477443,0.0359170,0.9561695,22.8297,200.288
                    4172.801,8.101139,13.642216,10.613150,8.407217,13.702534,12.705358,18.726892,-24.061922,287.471216,-1.2501992,-0.6140698,-2.4246911,22.8635,11.1118
                    4182.306,-31.527928,-21.185072,-24.187581,-31.464930,-26.965247,-29.064435,16.929309,-25.723470,248.861675,-2.4455393,-2.6070765,-1.0833611,22.8294,185.348
                    4193.002,-4.504420,-12.153210,-9.244328,-4.985266,-3.032084,-0.135783,13.318433,9.298703,272.076456,2.2859113,1.9920565,0.2451295,22.8098,73.812
                    4204.231,38.405565,40.205136,37.002002,33.678568,31.440856,35.473843,-10.973527,-0.863010,314.055433,0.6714043,-1.8373588,-2.6094600,22.8042,1.4111
                    4214.995,-21.458188,-20.478030,-22.314252,-19.999600,-19.234089,-21.706885,-4.646803,-8.395580,257.239791,-0.5945433,0.7463111,-0.9912661,22.7923,154.14
                    4224.343,-6.309505,-11.248375,-14.945419,-12.684369,-13.134632,-7.300899,-9.993354,-0.612857,267.094133,2.6439964,0.2994567,-3.2047805,22.7961,84.2163
                    4235.452,32.030809,29.183290,30.142279,34.225236,38.607837,39.579610,23.858360,-5.678294,310.947713,0.7509382,1.7950321,-2.3403403,22.7627,240.294
                    4246.004,-25.992766,-16.538259,-14.696506,-21.004400,-20.664324,-23.908939,15.505455,-4.656387,257.278026,-2.8083892,-2.2122652,-0.0963969,22.7755,50.8237
                    4255.165,-31.151487,-28.265350,-21.598865,-18.955143,-21.510813,-26.803690,14.483570,16.641784,252.562807,-2.1582972,1.2301639,-0.4843962,22.7535,137.784
                    4266.314,41.988827,41.304167,41.359488,39.668556,32.658357,36.764093,-21.443346,19.889927,315.413309,0.9430309,-1.4505095,-1.8281100,22.7407,37.9548
                    4276.337,21.854696,15.273720,13.680517,16.113285,26.135549,28.329745,25.283593,-21.699126,296.142405,2.5823708,1.5104383,1.5625684,22.7938,154.636
                    4285.557,12.989125,13.119642,21.190293,27.845298,21.160603,13.444457,-4.936064,29.749989,294.639924,-2.3062242,2.7451435,0.5851495,22.7819,33.3907
                    4295.179,-41.936086,-39.353060,-40.759752,-36.244045,-28.220574,-36.793449,17.120036,-29.216637,238.609166,-1.8977617,2.1290071,1.1311642,22.776,190.009
                    4303.731,-28.653386,-19.511843,-14.540888,-21.943608,-23.923588,-23.383544,27.326120,11.064617,254.414212,-2.4210667,-2.8761066,-2.3182950,22.7072,247.473
                    4314.463,4.040406,0.541153,3.081023,7.906982,9.250892,6.600831,6.153887,3.508240,283.438731,0.1872177,2.2043161,1.0178749,22.7241,178.622
                    4321.886,8.562545,15.231826,12.738551,7.686260,12.072031,13.355334,22.114569,-19.909518,287.958016,-1.1537922,-1.7575152,-2.9543634,22.7466,192.395
                    4331.315,14.736496,22.443384,28.092941,25.094789,18.540880,15.959756,6.045474,22.175757,297.959063,-2.7637435,-1.5787051,-2.2073502,22.6839,12.867
                    4340.907,12.222988,9.983443,17.781060,22.334374,20.915962,17.214456,16.469721,20.930947,293.534870,-0.6009957,2.3727113,1.0349574,22.7102,1.362
                    4351.561,-8.393301,-6.724841,-1.980329,-2.967221,-9.399172,-11.859043,-11.598831,23.745113,269.911072,-1.4132791,-0.2260044,1.4414093,22.6934,47.8276
                    4362.591,-36.036856,-40.016449,-37.444443,-34.829056,-32.466480,-28.450777,25.234286,6.009511,241.935669,1.4627944,1.0488488,-2.6972237,22.6725,4.79105
                    4371.145,-26.587390,-27.552735,-19.482222,-15.167409,-20.367923,-23.626647,6.999672,29.912286,254.153496,-1.0343475,1.7644572,-0.3315529,22.6712,88.4032
                    4380.783,24.251350,29.599430,32.130810,31.271869,25.400948,21.739812,-10.464781,14.036233,305.048301,-2.2334794,-0.6993363,-1.0023310,22.6739,132.173
                    4392.011,2.393312,4.430012,12.315454,14.238301,9.293494,4.972193,8.541060,26.180380,284.622656,-1.8858964,0.9583167,0.0697797,22.6583,121.073
                    4402.767,-29.457830,-36.018984,-33.505461,-35.770915,-35.864529,-28.511237,7.750281,15.399663,244.482022,2.9861975,-0.5058878,1.1313896,22.6682,184.814
                    4410.450,-37.237609,-32.056116,-34.112589,-32.305427,-37.844300,-43.492223,-29.118740,1.155477,240.289365,-2.2959489,-0.0021856,-1.4505161,22.6664,142.056
                    4420.630,-29.668254,-32.021935,-34.551386,-31.817784,-32.498190,-31.644011,-12.660161,-2.186964,245.906370,0.8789529,0.6926333,-1.3808567,22.6315,39.9726
                    4432.587,5.312192,4.490021,7.068521,9.313778,4.204356,3.165644,-11.997983,18.121517,282.890524,-0.3115084,0.5668934,-0.5954450,22.6297,81.7168
                    4441.439,-18.296129,-9.601046,-1.073810,-7.501361,-13.664820,-15.694523,17.356267,27.736816,265.033782,-2.9546266,-2.3254998,-0.4188519,22.6399,99.7712
                    4452.384,13.767114,17.330905,16.084904,17.029707,11.126079,7.146291,-28.928217,6.049310,290.183769,-1.7271830,-0.2415973,-0.6993870,22.5838,235.428
                    4463.031,26.812135,19.391338,20.935619,25.553780,34.706761,34.750057,29.604835,-13.009944,303.056272,2.2578025,2.5773419,2.3288165,22.5977,166.1
                    4474.438,0.676060,-0.715590,-0.040302,-4.940087,-4.302379,1.737415,10.032874,5.094230,276.773621,1.6414534,-1.7482071,-0.0448166,22.6447,198.276
                    4484.763,36.502748,38.588162,38.898892,38.171821,34.430567,30.821147,-20.549821,5.837627,313.548954,-1.5550818,-0.3185759,1.8860642,22.6286,6.90742
                    4492.134,17.495978,20.940355,26.815003,32.544729,28.801997,21.461121,7.859566,15.774253,302.296786,-2.7847276,2.0179691,-2.0211497,22.5782,12.9428
                    4499.018,18.334942,11.124771,11.240694,18.627833,15.369734,17.897489,-13.182956,14.455922,292.864680,2.1694246,2.1637802,-2.7233114,22.6387,208.032
                    4507.763,-25.382597,-22.067870,-19.170795,-24.311657,-32.807953,-29.768853,-13.541405,26.770722,250.775525,-0.4255282,-2.6179038,-1.3480501,22.6151,182.658
                    4519.786,31.175506,20.650080,20.334649,29.924326,24.725287,27.290099,-28.744045,20.109350,301.313506,2.8988136,2.9308034,-1.6352836,22.592,51.3531
                    4529.987,-31.843627,-36.577050,-36.542489,-30.218977,-26.793750,-28.085120,7.749454,-5.574319,246.434371,0.9096738,2.6097410,-0.4792167,22.6132,187.455
                    4540.313,-17.113807,-14.661527,-10.343050,-6.938609,-11.080283,-19.870557,-12.451572,12.657710,264.251890,-2.9091512,1.6404917,2.4831394,22.6566,224.605
                    4549.784,-35.188923,-41.453239,-40.509369,-34.626885,-38.641818,-35.500197,-10.892143,17.919845,239.657295,2.0031476,1.5426972,-2.7725005,22.5996,98.616
                    4560.831,39.499051,43.446635,35.667740,29.022252,32.090088,37.551599,-3.304395,-24.905206,313.130277,0.8390407,-2.7715970,-2.8745374,22.5554,18.164
                    4572.024,-15.755589,-10.082724,-7.930024,-14.288299,-23.496661,-23.248676,-23.318957,23.342672,260.159221,-1.6393546,-2.8692672,0.2275851,22.5914,73.8814
                    4582.677,-12.140599,-12.042576,-13.188213,-17.262156,-10.737242,-6.687969,26.557709,-15.386827,264.287707,1.1761749,-1.1444749,-0.3403236,22.5928,194.707
                    4593.894,-25.558434,-19.419643,-16.162960,-21.583554,-30.238207,-32.166631,-20.019431,22.885309,252.122506,-2.3053320,-2.2580945,0.9589653,22.5895,233.338
                    4606.039,14.555951,8.945515,6.542903,8.549420,15.784100,20.084769,19.406290,-16.380454,289.336642,2.4991612,1.1043530,-0.8966686,22.6049,93.8411
                    4617.044,1.326910,8.092189,4.652621,-0.498462,-6.270315,-5.358386,-24.348412,1.768202,277.307324,-1.0764072,-2.8295882,-2.5547108,22.604,29.0579
                    4625.678,37.143724,32.669472,37.452535,40.353514,40.334336,41.337757,14.241917,14.998290,315.628879,1.0397355,1.4977526,0.2952751,22.5736,194.717
                    4636.378,23.929310,25.478385,20.586204,18.899013,19.708541,22.091786,-8.045282,-13.114477,299.557745,0.5208752,-0.9849105,-2.3640877,22.5926,129.737
                    4646.102,-21.273078,-25.144242,-30.842201,-23.738655,-19.761350,-20.840750,-8.629497,-20.990009,253.562938,1.1304303,2.5779774,-2.1926631,22.6298,233.196
                    4655.970,-17.241230,-15.119718,-4.114778,-4.324588,-7.582573,-12.131953,23.428369,29.200372,265.175716,-1.7990365,0.9616986,2.1440324,22.5942,132.624
                    4665.343,6.860838,3.711224,5.902482,10.189941,3.212348,4.046662,-18.560470,24.264871,281.932940,0.6795893,0.8797023,-2.0415694,22.5782,204.255
                    4673.957,-14.249993,-12.224386,-17.318368,-10.727827,-10.990541,-18.359446,-25.550385,-17.486335,262.249510,-1.6691296,2.0883583,-1.3927540,22.6281,247.483
                    4683.078,-1.043789,2.743757,-2.214369,0.655508,4.383468,-3.738637,-12.908810,-28.424674,276.343187,-2.2677456,0.9512014,1.1197185,22.5934,72.119
                    4692.965,1.850729,0.184957,4.952125,9.195744,4.648049,3.105370,-0.891923,22.248664,281.235698,-0.3319296,1.4038022,-1.2099441,22.615,234.069
                    4701.847,-20.586487,-28.362077,-29.936909,-26.204307,-21.092253,-19.628032,2.011545,-9.676799,253.758532,2.3375549,1.7511723,2.2523465,22.6167,90.1832
                    4710.889,-24.064587,-19.007450,-26.464838,-25.358534,-24.615124,-28.520614,-21.768904,-25.046917,251.229485,-1.3481504,-0.0013513,-2.2870456,22.5999,129.665
                    4724.247,33.818899,39.250864,41.188029,42.505540,39.228477,34.041884,-2.363119,5.305271,316.566201,-2.4819121,0.2225442,-1.7286928,22.6291,99.3989
                    4731.896,5.379030,8.904838,8.392336,14.928243,16.313647,8.839875,4.110306,-11.759231,288.395227,-2.3376713,2.4425486,-2.7410508,22.6549,25.9473
                    4743.743,-32.884138,-34.285062,-38.612525,-46.505695,-37.653230,-30.747822,19.828344,-25.367167,239.258378,2.5662561,-2.7008512,1.9151852,22.6557,188.78
                    4754.112,-24.716210,-18.255090,-18.910068,-24.371958,-26.934085,-25.923456,-0.986739,1.090478,255.090460,-1.2264801,-2.4640554,-2.0940106,22.6524,26.0401
                    4766.364,27.140943,24.895495,21.119540,29.559392,29.746200,24.356100,-21.947931,-11.458538,303.137313,-0.4026764,2.8910874,-0.9877771,22.6293,79.1075
                    4777.156,-26.503370,-20.758516,-21.794157,-23.762929,-30.275857,-34.025289,-28.789893,6.759393,250.236980,-2.2404808,-1.3133265,-0.1989498,22.6738,150.874
                    4787.647,30.492993,28.844377,24.129999,26.018712,21.774638,24.671729,-29.297612,1.865696,302.395106,1.4218784,-0.2175272,-3.1291403,22.6687,116.739
                    4796.459,36.259392,37.816590,31.516579,28.186577,32.844317,34.800190,-2.544899,-25.973665,310.442347,0.5692850,-1.3570745,-0.4427026,22.6626,127.07
                    4804.074,18.664222,15.009094,14.716792,12.819384,16.824912,23.373209,20.293340,-3.516159,294.296389,2.3161050,-0.5210724,-1.2331215,22.6919,6.94641
                    4812.316,17.980381,16.764815,21.210422,14.973063,11.718690,18.448596,9.518004,23.451890,293.787959,1.4555364,-2.1718830,0.3936735,22.6711,28.9979
                    4819.638,41.413933,42.071559,33.734815,27.333498,32.292509,35.805506,-13.518082,-29.780437,311.439278,1.0914206,-2.7278696,1.8029988,22.7217,172.371
                    4830.548,24.433270,28.609490,22.092134,22.613018,23.959249,17.227755,-27.974335,-25.864421,298.324709,-2.2341814,-0.2235656,1.6480127,22.6976,213.715
                    4841.328,9.600418,11.306497,12.721835,11.367004,3.681346,3.235032,-24.684891,20.144568,284.781622,-0.8136369,-0.9862502,-0.1077043,22.7172,248.792
                    4852.701,-30.528502,-32.564302,-27.732363,-22.735593,-23.341818,-25.593954,13.710779,12.966941,250.464962,-0.2962967,2.0686259,-0.9255498,22.7023,138.706
                    4864.421,15.249569,19.014630,16.391829,18.347610,21.435750,15.301702,-1.746819,-20.243988,295.067403,-1.8891460,0.7757169,0.1326183,22.7293,9.10947
                    4872.900,26.925280,27.546441,21.832960,19.892850,21.846941,24.192900,-10.200887,-17.231420,301.163879,0.7714591,-1.0081115,-1.2142133,22.7631,179.333
                    4880.684,22.556291,16.317754,13.456670,15.880098,20.326326,22.943499,-0.210654,-11.699519,296.600069,2.2524866,1.0660588,0.9070406,22.733,213.004
                    4889.265,21.238443,18.516539,22.398996,29.784951,23.175592,21.475998,-10.550931,25.514642,299.376618,-0.0464408,2.0060329,-2.9939153,22.7517,173.052
                    4897.062,25.884134,28.088034,25.535287,23.361022,23.613088,22.323509,-11.123760,-9.082174,302.678690,-0.6642805,-0.9425826,0.9487991,22.7502,126.87
                    4906.844,21.012336,21.392623,15.539006,13.537347,13.782129,18.026165,-12.743257,-11.964652,294.833664,1.2691406,-1.2357031,-2.7109985,22.7556,65.3977
                    4916.319,27.862098,23.395180,29.276185,29.844508,31.817181,32.536566,21.413810,12.652493,306.052654,1.2452052,1.1721712,2.7203969,22.8024,33.1858
                    4925.175,38.024891,34.899110,31.996791,32.863955,33.454825,34.429369,-14.709437,-5.728851,312.062211,0.9875430,0.2176124,0.9712847,22.7892,78.111
                    4934.606,9.196917,5.442208,-1.901115,1.942454,4.814299,4.357435,-23.884758,-22.020225,280.018758,1.1562717,1.1250317,0.1241612,22.8098,77.1304
                    4942.937,-2.379862,-6.603963,-6.184103,0.590225,-0.743886,-2.114118,-8.023159,6.128963,275.176672,0.6181673,2.3429445,-1.3265875,22.8246,66.1821
                    4951.470,18.627701,24.559065,17.931937,11.796927,11.041703,12.118534,-20.755573,-17.118779,292.773239,-0.7005440,-2.8437876,-1.0251828,22.8227,83.763
                    4959.651,29.281244,30.666251,27.892606,25.959237,25.124137,26.735631,-9.531767,-4.480928,305.680233,0.2055989,-1.0568641,-1.2473399,22.8498,249.781
                    4967.376,36.891695,36.372133,37.272363,42.230457,51.322053,44.245094,26.784401,-23.732408,316.927685,-0.8183676,2.5460255,2.1323032,22.8884,165.047
                    4978.740,-39.239178,-33.057867,-31.659274,-37.881558,-39.974467,-39.015785,6.843417,5.025427,241.347117,-1.2821734,-2.5029423,-1.0730629,22.8858,137.807
                    4987.831,-2.393924,-7.820315,-1.215023,2.781730,-1.356623,-0.848869,2.443804,29.339133,274.644794,0.8787114,1.8263550,0.6340518,22.8797,241.235
                    4999.618,32.680156,37.643525,38.402815,36.648550,36.955831,31.977714,0.618170,-5.626646,313.953407,-2.1595595,-0.4943748,1.4112459,22.9033,211.396
                    5009.798,-27.535954,-19.119183,-20.303117,-27.145808,-21.216889,-22.659518,27.060351,-22.936129,252.609091,-1.8585833,-2.2274738,-0.3281114,22.9438,171.896
                    5019.528,19.864570,16.084213,20.806227,18.598336,21.530153,25.598040,27.650979,9.354990,296.885772,1.8330376,-0.0703646,1.5023738,22.8994,173.293
                    5029.579,-0.716298,-6.485443,-11.786831,-8.671173,-2.579196,1.428477,3.671282,-20.635657,272.546186,2.6044604,1.2413859,-1.4811665,22.9019,120.739
                    5040.385,-27.851806,-21.457283,-24.611963,-22.787432,-18.147229,-23.944835,11.318792,-26.395338,253.352003,-2.4196714,0.8762883,-2.4927350,22.9317,4.27423
                    5049.262,16.911454,11.870753,15.274771,17.620476,14.693136,17.002903,-2.179335,19.919055,293.015733,1.3628998,0.9565220,0.1342684,22.9747,10.1737
                    5056.460,40.307582,34.808616,34.249738,33.860762,29.315920,36.029228,-18.187455,17.400163,311.713800,2.5873651,-0.6746169,-1.0102034,22.9601,165.261
                    5067.856,-22.044117,-24.404831,-27.740036,-29.344880,-30.781650,-25.029994,-12.381366,0.867810,251.406528,1.9681319,-1.1186397,-1.9211805,23.0104,138.834
                    5079.175,21.887182,20.359781,17.147136,15.090577,19.127796,22.610884,5.232009,-14.034292,297.214082,1.4137319,-0.7085302,-0.1664312,22.9789,212.001
                    5088.173,-8.713843,1.491573,2.886326,-4.821156,-6.189164,-8.481371,9.171877,-1.578407,274.156411,-2.8268675,-2.9239406,-0.3673108,23.0086,239.579
                    5098.823,30.499187,26.279350,32.719198,26.631470,24.002250,32.396618,16.281138,29.564443,304.600247,2.5110781,-1.6857003,1.4581027,23.0287,103.421
                    5110.262,-36.942860,-37.102341,-32.268051,-38.662860,-39.102915,-35.574299,15.703051,15.104825,240.638517,0.7908455,-1.7027801,2.5783528,23.0438,69.5144
                    5123.620,27.273454,30.522274,28.604736,28.824507,31.685569,28.349631,3.872947,-15.867706,306.962169,-1.2146815,0.1544081,-0.3661598,23.0821,134.18
                    5133.008,0.838715,-6.492367,-8.965092,-7.777141,-6.364034,-1.628403,-10.334911,-1.333522,273.003960,2.7619315,0.4549756,1.1195677,23.0453,90.6444
                    5142.771,-17.339992,-18.616352,-16.793606,-11.703603,-7.128435,-8.047546,29.090019,-6.053939,263.072463,-0.1472645,2.2136239,-2.9274938,23.1204,13.1643
                    5153.960,-32.519180,-32.497089,-34.476960,-39.916787,-41.882148,-36.436054,-10.100156,3.662105,241.768818,1.2205559,-2.3637195,-0.2756098,23.1094,230.397
                    5164.273,6.519088,11.885276,13.856886,12.267846,14.840954,11.274278,20.871419,-7.275679,289.046488,-1.9329055,-0.2785053,-0.4612935,23.1393,211.236
                    5171.648,18.312030,14.505909,9.257436,11.526456,14.809615,18.815313,-3.175326,-15.237693,292.294641,2.1060796,0.6705191,-2.5610874,23.1301,74.489
                    5181.499,1.628851,0.281260,2.156869,-4.646522,-8.674766,0.906454,3.272976,21.262642,275.912905,2.1415285,-2.9940811,-1.6264111,23.1784,128.506
                    5191.500,0.578663,6.990033,6.636509,3.015564,6.053042,4.401209,18.359746,-13.340340,281.806280,-1.6983710,-1.1969415,-1.3235859,23.1454,217.511
                    5201.848,28.078977,19.376393,15.155823,16.888578,18.829679,23.305173,-19.312381,-6.102878,297.682025,2.9658887,0.6140024,2.1324588,23.1878,16.6372
                    5210.719,17.804300,12.518870,16.752187,17.619727,19.757659,24.098002,24.647048,11.304559,294.825345,2.0013123,0.7804969,-0.1774231,23.1757,44.1505
                    5221.976,4.198124,7.198379,2.626672,1.232555,-3.502567,-1.923680,-26.859331,-0.450099,278.326012,0.0744473,-1.4484057,-3.1952317,23.1935,153.349
                    5232.030,38.549170,33.172262,30.131591,31.205765,40.373939,45.689456,26.635076,-22.098448,312.257334,2.7015457,0.8711361,-1.2002800,23.2023,112.769
                    5243.222,-14.826777,-10.514705,-14.472385,-15.608853,-18.715599,-18.747174,-18.118731,-4.812724,262.008033,-0.6331352,-1.1235890,-3.1497795,23.2422,208.576
                    5252.493,34.950399,33.765592,41.149867,36.954633,36.487685,38.806198,23.262277,20.846676,313.182749,0.7285587,-0.6090097,2.5491268,23.2419,242.18
                    5262.615,12.836666,9.018504,8.741705,13.284082,18.894106,19.231881,19.753177,-11.227995,290.857074,1.0631519,2.0570106,-1.2440861,23.2294,210.307
                    5272.499,-1.913095,1.343133,2.963342,-1.181075,-2.654460,1.329592,14.749825,7.969020,277.630502,-0.1407286,-1.9131071,-3.1700324,23.2814,58.7136
                    5281.159,3.809368,2.064510,-0.591939,-1.477470,-2.918238,2.511720,-7.284753,1.890793,278.701648,1.7344203,-0.8871062,-2.8876378,23.2713,155.187
                    5291.969,-30.738084,-34.511304,-32.549759,-38.871645,-42.748811,-32.891371,-1.503340,22.822227,241.801407,2.7502163,-2.5317823,-0.0774658,23.3066,89.7465
                    5302.723,-27.275628,-24.147814,-25.343128,-18.027404,-24.324821,-31.640576,-29.355842,5.313286,251.189471,-2.0612915,1.8815734,-3.1577901,23.3094,2.5824
                    5310.479,-9.824029,-9.566532,-10.227230,-4.996621,-1.187053,-6.231901,8.209409,-14.006992,270.749566,-0.9549807,2.1847558,-0.6665933,23.3149,226.522
                    5317.398,-16.324582,-23.823128,-21.673911,-18.080632,-15.617897,-14.078155,7.223189,5.317578,259.860663,2.0691970,1.9000507,2.0146356,23.321,95.6525
                    5326.393,-22.955994,-21.983772,-16.234218,-11.861271,-16.379188,-20.061778,5.133648,21.334573,259.010879,-1.4520917,1.4192440,-1.8228562,23.326,72.6292
                    5334.044,-16.486974,-11.181594,-1.108472,0.147701,-4.331641,-8.609025,28.239269,28.045199,267.917982,-2.9482336,0.3990028,-2.3814725,23.3216,142.359
                    5342.071,14.682082,13.436722,17.960098,20.869179,20.247598,19.028042,13.915201,12.278219,295.287329,-0.2252855,1.3086318,-0.6715352,23.3344,188.723
                    5353.670,-41.487557,-33.544198,-34.408733,-37.204065,-35.484013,-40.652644,6.354284,-14.648614,240.621929,-2.7195085,-0.9967772,-0.1858798,23.3427,65.2684
                    5360.572,-32.337635,-30.918327,-32.333360,-29.792967,-23.434756,-29.700371,9.979180,-23.219364,247.161267,-1.2239470,1.2798023,1.9070128,23.3485,166.507
                    5371.092,-4.220605,-2.588063,-0.516553,-6.887312,-3.801526,-0.962365,22.272686,-1.442015,274.069020,0.4833825,-1.9055865,1.4946679,23.3284,17.2727
                    5381.423,16.780457,20.912100,15.294564,12.691087,12.298901,8.262658,-29.419766,-17.775948,290.119125,-1.8135703,-1.3977568,2.1384622,23.3316,74.0022
                    5391.174,-32.015459,-30.064980,-22.684815,-22.161695,-24.389503,-28.375447,15.656403,19.016159,250.381728,-1.5789153,0.7744332,1.1472841,23.3532,102.969
                    5400.455,1.218416,-0.001066,-9.944177,-8.515757,-5.155921,-3.504611,-22.745024,-29.409583,270.989336,1.4037825,0.1563839,-1.9299036,23.3492,216.732
                    5409.428,23.909077,30.985538,31.896613,26.177276,20.634436,17.798327,-17.485003,8.814288,302.708927,-2.4877287,-2.3393133,1.2295186,23.379,35.9436
                    5419.867,24.200856,15.137769,13.667432,22.029673,17.414173,20.568268,-27.134737,15.418174,295.002111,2.8516549,2.3462497,-2.4453237,23.4339,143.044
                    5431.971,-27.081269,-25.874365,-16.355258,-11.038102,-15.646367,-23.284894,10.516241,27.659245,256.550963,-2.4510279,2.5199285,0.7282727,23.4039,248.974
                    5442.651,-25.231748,-27.541998,-32.757163,-29.219508,-23.885042,-22.834359,3.335255,-22.645205,250.240082,1.1749274,1.3795969,-2.3246480,23.4235,169.378
                    5456.223,36.126425,38.175735,40.615113,34.254689,32.198445,37.783472,12.574243,12.996852,314.124389,0.5333248,-2.5529948,-1.4771833,23.429,16.1842
                    5465.408,5.098641,5.307979,-0.048574,-2.359774,-5.625762,-1.417179,-26.334520,-2.277477,276.936634,1.2282579,-1.6484990,-2.2019200,23.4233,112.304
                    5476.274,-15.516673,-18.517124,-12.944661,-14.490546,-13.700678,-10.625644,23.032506,15.489632,262.349671,1.2602329,0.0566618,1.1101135,23.3965,18.4755
                    5485.460,-36.036556,-36.191187,-29.164761,-22.637679,-28.721335,-35.570239,-5.131108,26.655085,245.336946,-1.9873435,2.5631026,0.1718521,23.4082,24.0156
                    5494.992,-35.215852,-34.832415,-32.565297,-34.250916,-31.709569,-27.737093,29.570492,1.974887,243.649679,0.4666369,-0.5349906,-2.7339262,23.4339,27.8429
                    5505.556,29.355867,21.236517,18.380188,24.337743,29.679819,31.496017,2.086981,-13.065080,303.699262,2.5246317,2.4351751,0.1330519,23.4569,106.013
                    5513.251,40.526775,36.995711,37.407062,40.057761,42.442229,42.952891,7.101225,-2.183794,318.276722,0.9853931,1.2143953,0.0954564,23.4247,97.7054
                    5523.614,22.387350,27.301193,30.943615,26.117388,21.425715,21.035034,-0.077282,16.297351,302.615066,-1.4704557,-1.8762548,0.0626811,23.4276,40.5654
                    5531.148,34.252828,34.161803,40.467167,38.390885,32.476502,34.254338,2.447264,30.102572,312.015606,-0.0724363,-0.7078534,0.1251127,23.4485,36.4296
                    5538.551,6.932190,12.613281,23.364191,19.337788,15.140735,10.820480,22.704938,28.658904,290.094932,-2.5452864,-0.5559370,2.1972645,23.4412,81.7729
                    5546.129,24.360460,23.535155,23.352379,30.087044,34.550297,28.612297,9.681677,-14.437347,305.089494,-0.8991837,2.8471266,-0.2562306,23.4771,94.3539
                    5554.161,-0.839825,-3.137197,-7.086065,-2.349714,3.451241,1.744456,4.280422,-22.753899,275.789623,0.5518395,1.9339041,-0.9219772,23.4203,109.556
                    5561.372,-14.307805,-10.884621,-6.498651,-0.818124,-10.826488,-18.713610,-25.720259,26.434511,265.017499,-2.8862850,1.4516680,-1.3743415,23.449,168.693
                    5569.419,-33.273569,-39.537860,-40.620824,-37.790739,-27.219029,-26.676793,26.208579,-22.603476,241.494062,2.2778663,1.7016596,2.4836199,23.4425,98.2914
                    5581.587,27.213936,30.063860,29.395937,28.237758,33.397866,32.986918,23.419187,-16.066575,306.791518,-0.5912701,-0.1171321,-1.4740749,23.4382,40.5556
                    5592.146,13.033896,5.265284,-1.421019,1.359283,2.377007,6.562722,-28.964515,-10.502050,280.797578,2.8711019,0.6561257,0.5518219,23.4258,32.2563
                    5600.459,25.499947,27.528648,23.087730,17.972412,19.991537,24.166102,-0.928462,-14.065205,300.936183,0.7629452,-2.1264439,-1.3017871,23.4377,18.8954
                    5607.706,33.418095,27.622593,20.514567,26.259089,28.486315,29.204871,-24.588489,-17.906191,303.909985,1.9131848,1.8088675,-0.8224087,23.4298,207.597
                    5617.936,-23.961623,-27.459244,-35.088700,-27.486236,-23.409990,-27.085042,-21.841677,-27.509684,248.222340,0.5561544,2.6418032,-0.5820237,23.4503,68.3901
                    5625.587,-8.528262,-8.715280,-10.371572,-3.868766,-0.228001,-7.490323,-2.287833,-17.175739,271.136055,-1.2922363,2.6045295,0.6406527,23.4688,4.33624
                    5636.778,26.514140,26.482792,29.889791,31.369175,30.795887,27.926451,5.312640,7.527533,306.969605,-0.7304088,0.8977215,1.0782443,23.4634,10.3866
                    5644.601,-5.073916,0.754636,0.163290,-0.862466,-5.448703,-8.226787,-14.045059,3.872504,274.709525,-1.8806305,-0.9659481,-2.1038828,23.4544,231.743
                    5653.765,-3.151376,-6.822342,-7.180543,2.020119,-4.073312,-6.592145,-27.700592,14.423013,271.847672,0.3962167,2.5672889,-2.9967938,23.4014,71.8649
                    5664.404,6.075117,7.874060,11.041943,5.537764,4.298534,9.720996,19.303905,12.938335,284.556810,0.4740202,-2.1792630,-1.8901486,23.43,244.034
                    5675.390,27.449473,24.735800,23.285681,30.603393,32.953173,25.911630,-12.341755,-11.967869,305.147736,-0.8715358,2.8924636,2.0424759,23.4109,59.1736
                    5683.173,24.637423,21.570164,20.379609,18.522732,15.063888,17.775077,-24.067397,9.213872,296.506121,0.9888516,-0.8128446,1.8528329,23.4537,235.757
                    5692.010,46.010683,39.097024,34.634112,41.435399,44.840843,41.836945,-21.879226,-16.215192,317.990908,0.9378697,2.5300845,2.6983638,23.4174,129.55
                    5702.872,-20.751004,-18.990953,-24.874419,-18.334611,-15.076640,-22.673387,-15.988545,-27.585341,256.000444,-1.5534918,2.3128118,-0.8866337,23.3846,243.263
                    5712.706,19.495433,17.169175,14.520656,11.883327,10.228563,13.871162,-18.993883,1.517425,292.057505,1.2742406,-1.2146081,1.0062661,23.435,45.2667
                    5723.413,33.073479,37.955401,35.554017,27.750121,30.338206,33.555781,10.344378,-13.075076,310.769679,-0.1593971,-2.9289173,-0.5551062,23.417,249.501
                    5734.558,3.431237,10.239897,15.018634,7.892977,6.850689,7.503839,24.133246,9.905097,285.330023,-1.6217337,-2.4688869,-0.5551283,23.3802,237.722
                    5741.771,13.870583,8.149850,7.778411,7.270142,2.929839,6.572809,-26.964973,15.488791,283.957931,1.6336186,-0.2065678,2.1894223,23.3995,56.2241
                    5752.587,-2.068228,-8.846103,-7.206928,-7.409958,-4.990435,-0.431215,9.134138,5.682206,272.878890,2.6105532,0.4431895,2.0487965,23.3801,145.23
                    5761.381,-24.930206,-35.127609,-32.880806,-30.369308,-34.053241,-28.884976,-16.862885,24.026691,245.380333,2.9733348,1.2421335,2.1430581,23.392,56.4215
                    5771.281,-33.912570,-32.443313,-32.607636,-28.378682,-27.474753,-30.409770,6.672316,-5.308931,247.223621,-0.9650219,1.4776581,-2.8391757,23.3858,156.575
                    5782.183,42.133524,38.786990,41.175009,37.506265,36.999569,43.694827,10.704422,13.457608,317.720830,2.0963883,-1.2309586,0.0001141,23.3823,86.2655
                    5789.891,14.830903,7.425624,10.087078,13.214490,14.400935,18.005555,9.879362,10.748373,290.852221,2.3740868,1.5212935,0.4025325,23.3703,19.4353
                    5797.379,9.682512,10.532668,13.242199,15.569402,13.716137,7.649056,-8.353312,6.297017,289.762618,-1.7601207,1.2238026,2.4811099,23.377,210.894
                    5806.513,-1.965331,0.578415,6.194768,10.018365,10.025186,4.640428,21.647345,8.177461,282.078224,-2.0408359,1.7129497,-1.1995032,23.3705,64.511
                    5816.445,14.228028,7.896778,-1.709720,2.134490,7.376441,9.090437,-24.567914,-29.838592,281.596362,2.3375972,1.1138350,0.5039259,23.3054,82.5437
                    5824.623,-22.384695,-19.963191,-17.907928,-16.754805,-12.214294,-16.449538,23.437545,-10.028778,259.299215,-1.2732695,0.9278699,0.3609262,23.3711,149.392
                    5832.980,-3.199404,-5.935257,-3.075217,-5.304854,-7.750969,-1.748171,7.314454,18.366920,272.970335,1.6699344,-0.9943321,-1.2267458,23.3275,133.164
                    5841.028,31.976186,29.374257,24.961020,22.080756,28.561663,32.312252,6.198283,-21.855736,305.410536,1.8971016,-0.9375197,1.3381383,23.3009,205.363
                    5850.816,39.101768,36.759465,37.150415,42.452136,39.388066,39.189010,-8.676161,9.584627,316.916183,0.4491373,1.4612162,-2.8451207,23.3169,95.7878
                    5863.650,-26.020314,-23.627245,-24.851568,-25.733247,-25.779827,-25.684768,0.576977,-4.220278,252.967688,-0.4268542,-0.5318370,-1.7460030,23.3151,65.7059
                    5872.851,19.126984,24.380046,29.882207,31.832164,31.521672,24.749832,20.280286,5.793274,304.277633,-2.8878153,1.0510087,-0.6968794,23.3127,87.7004
                    5883.476,-35.104379,-39.167408,-33.556059,-35.248326,-33.491015,-30.659390,22.808317,13.887332,242.198647,1.6176101,0.2564015,2.4766960,23.3001,129.261
                    5890.538,-30.904355,-30.490953,-29.446358,-28.866248,-33.779331,-37.708646,-25.768542,11.305985,244.693611,-1.4516164,0.2621021,2.5135179,23.2882,182.976
                    5902.162,25.309231,18.798555,22.819759,21.301193,21.701100,27.490049,12.647978,16.598633,300.254059,2.6541122,0.0485636,1.8483936,23.2936,123.32
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [diagnoses]
      operationId: listDiagnoses
      summary: The latest diagnosis jobs
      description: The 100 most recently created diagnosis jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/diagnoses/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [diagnoses]
      operationId: getDiagnosis
      summary: A diagnosis job's state, progress and result
      description: |
        As for a study job. When succeeded, `result` is a DiagnosisResult with `input_hash`.
        While running, `progress.stage` reads "baseline", "identifiability", "geometric
        calibration", "selecting effects", "final fit" or "findings", and `progress.best_so_far`
        is null. The `request` is echoed with its whole `recording_csv`. A job whose recording
        the diagnosis refuses after the request was accepted fails with a 422 `error`.
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/DiagnosisJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [diagnoses]
      operationId: cancelDiagnosis
      summary: Cancel a diagnosis job
      description: |
        A queued job is `cancelled` at once (200); a running one is asked to stop (202, state
        `cancelling`) and becomes `cancelled`, without a result, at its next stage (or round of
        the effect selection); a job that has already ended is 409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  # commissioning (issue 13): plans, instrument registration, compensation; docs/commissioning.md
  /api/v1/plans:
    post:
      tags: [commissioning]
      operationId: planCalibration
      summary: Choose and order the poses to measure for a calibration (D-optimal)
      description: |
        Answered at once. Chooses `stops` poses (or the smallest number reaching
        `target_accuracy_mm`) from `candidates` reachable poses of the workspace box by D-optimal
        design on the scaled identification Jacobian, orders them for the planned `effects`
        (backlash, lead_scale, lead_periodic, thermal_growth; both approach directions, reference
        stops at home), and predicts the 1-sigma of every parameter and the position accuracy after
        calibration. `candidates` is at most 2000 and `max_stops` at most 1000 here. 422 for an
        unreachable workspace (`/workspace`), too few stops (`/stops`) or an unknown effect.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/PlanRequest'
            examples:
              tracker-plan:
                summary: 40 stops for a laser tracker, backlash made identifiable
                value:
                  preset: paper-prototype
                  instrument: {kind: position, position_noise_mm: 0.005}
                  effects: [backlash]
                  stops: 40
                  candidates: 300
      responses:
        '200':
          description: The plan (indices, predicted 1-sigma, accuracy, program and its CSV).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CalibrationPlan'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/registrations:
    post:
      tags: [commissioning]
      operationId: registerInstrument
      summary: Fit a laser tracker's frame and reflectors; return the base-frame recording
      description: |
        Answered at once. `tracker_csv` is a tracker recording (docs/commissioning.md:
        reflector<k>_x_mm.. columns, a `# frame: tracker` line). Fits the tracker-to-base
        transform, the reflector offsets and (unless `fit_geometry` is false) the geometric
        parameters with a robust loss; rejected measurements are listed. `recording_csv` is the
        base-frame recording `POST /api/v1/diagnoses` reads.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/RegistrationRequest'
      responses:
        '200':
          description: The fitted transform and reflectors with 1-sigma, the rejected measurements, the recording.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Registration'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/compensations:
    post:
      tags: [commissioning]
      operationId: compensate
      summary: Corrected joint commands and controller compensation tables from a calibrated model
      description: |
        Answered at once. From `calibrated_model` (or a whole diagnosis report under
        `diagnosis`): the corrected joint commands for `poses` (in order), and per-joint tables
        over each slider's stroke (`rows` <= 256) written in the `formats` asked:
        linuxcnc_type0, linuxcnc_type1, sinumerik, twincat, csv, plc_thermal, geometry_json,
        kinematics_parameters. A model from another geometry is 422 at
        `/calibrated_model/geometry`; a table over its row limit at `/rows`.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CompensationRequest'
            examples:
              tables-and-commands:
                summary: LinuxCNC and CSV tables and two corrected poses from a model with backlash on leg 2
                value:
                  preset: paper-prototype
                  calibrated_model:
                    geometry:
                      name: paper-prototype (calibrated)
                      ik_branch: platform_above_joints
                      home: {position_mm: [0, 0, 278.256], rotation_deg: [0, 0, 0]}
                      legs:
                        - {base_anchor_mm: [47.04, 104.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [20, 95, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                        - {base_anchor_mm: [114.04, -11.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [92.272, -30.179, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                        - {base_anchor_mm: [67, -93, 43.5], axis: [0, 0, 1], platform_joint_mm: [72.272, -64.821, 0], bar_length_mm: 236.55, stroke_mm: [-100, 100]}
                        - {base_anchor_mm: [-67, -93, 43.5], axis: [0, 0, 1], platform_joint_mm: [-72.272, -64.821, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                        - {base_anchor_mm: [-114.04, -11.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [-92.272, -30.179, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                        - {base_anchor_mm: [-47.04, 104.524, 43.5], axis: [0, 0, 1], platform_joint_mm: [-20, 95, 0], bar_length_mm: 236.5, stroke_mm: [-100, 100]}
                    joint_zero_offset_mm: [0.01, 0, 0, 0, -0.02, 0]
                    screw_lead_mm: 10
                    effects:
                      - {effect: backlash, leg: 2, coefficients: [0.02], coefficient_names: [dead_band_mm]}
                  poses:
                    - position_mm: [1, 2, 280]
                    - position_mm: [-3, 0, 270]
                  rows: 21
                  formats: [linuxcnc_type0, csv]
      responses:
        '200':
          description: The commands (if poses were given) and the export (tables, thermal terms, files).
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Compensation'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/checks:
    post:
      tags: [checks]
      operationId: createCheck
      summary: Start a design check of candidate geometries against an accuracy budget
      description: |
        Validates the request (422 naming the field, e.g. `/budget/limits/2/max_mm`, or
        `/budget/monte_carlo/samples_per_pose` when a quantile limit needs more samples than the
        budget gives: the reason states the number needed) and queues a job that evaluates every
        limit of the budget for each candidate in turn (as `hexaglide check`). A broken limit is
        not an error: the job succeeds and its result says which limits are broken, by how much
        and where (`passed: false`). A candidate that cannot reach a workspace pose fails the
        limits that need the pose, with `measured: null` and the reason in `detail`. Answers 202
        with the job's `Location`. See docs/check.md.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/CheckRequest'
            examples:
              prototype:
                summary: The paper prototype against a 0.1 mm budget (fails)
                value:
                  budget:
                    name: 0.1 mm placement
                    tolerances:
                      bar_length_mm: 0.2
                      axis_position_mm: 0.1
                      axis_orientation_arcmin: 20
                    workspace:
                      grid:
                        x_mm: {min: -30, max: 30, step: 15}
                        y_mm: {min: -30, max: 30, step: 15}
                        z_mm: {min: 0, max: 0}
                    workspace_origin: home
                    monte_carlo: {samples_per_pose: 300, seed: 1, confidence: 0.95}
                    limits:
                      - {name: horizontal deviation, quantity: monte_carlo_horizontal_max, max_mm: 0.1}
                      - {name: horizontal deviation p99, quantity: monte_carlo_horizontal_quantile, quantile: 0.99, max_mm: 0.1}
                      - {name: bars apart, quantity: bar_clearance, min_mm: 10}
                  candidates:
                    - preset: paper-prototype
      responses:
        '202':
          $ref: '#/components/responses/JobAccepted'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '503':
          $ref: '#/components/responses/QueueFull'
        '500':
          $ref: '#/components/responses/InternalError'
    get:
      tags: [checks]
      operationId: listChecks
      summary: The latest check jobs
      description: The 100 most recently created check jobs, newest first, without requests or results.
      responses:
        '200':
          description: The jobs.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/JobList'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/checks/{id}:
    parameters:
      - $ref: '#/components/parameters/JobId'
    get:
      tags: [checks]
      operationId: getCheck
      summary: A check job's state, progress and result
      description: |
        As for a study job. When succeeded, `result` is a CheckResult with `input_hash`; its
        `passed` is the verdict. While running, `progress.stage` names the candidate and its stage
        ("reachability", "Monte Carlo study: pose k of n", "first-order propagation").
      responses:
        '200':
          description: The job.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CheckJobStatus'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '500':
          $ref: '#/components/responses/InternalError'
    delete:
      tags: [checks]
      operationId: cancelCheck
      summary: Cancel a check job
      description: |
        A queued job is `cancelled` at once (200); a running one is asked to stop (202, state
        `cancelling`) and becomes `cancelled` after its current pose; a job that has already
        ended is 409.
      responses:
        '200':
          $ref: '#/components/responses/JobCancelled'
        '202':
          $ref: '#/components/responses/JobCancelling'
        '400':
          $ref: '#/components/responses/Refused'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
  /api/v1/recordings/assemble:
    post:
      tags: [diagnoses]
      operationId: assembleRecording
      summary: Join a controller joint trace and an instrument pose trace into a recording
      description: |
        Recording assembly (docs/recording-assembly.md), answered at once; the body is capped by
        the service's payload limit (8 MB by default; use `hexaglide recording assemble` for
        longer traces). Finds the stops in the joint trace (every joint within
        `still_tolerance_mm` for `min_dwell_s`), aligns the two clocks on the motion onsets
        (controller = offset + (1 + drift) x instrument, with standard errors), averages each
        stop's valid samples after settling, rejects stops with dropouts, too few samples or an
        unsteady measurement (saying why), joins the covariates, and returns the recording CSV
        (every stop a row; rejected ones with empty pose cells; the extra columns `dwell_s`,
        `n_samples`, `x_sd_mm` ... `rz_sd_deg`) and the report. Errors are 422 with the JSON
        pointer of the text (`/joints/text`, `/measurements/text`, `/covariates/text`) or the
        option, the reason naming file, line and column.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              $ref: '#/components/schemas/AssemblyRequest'
      responses:
        '200':
          description: The assembled recording and the report of what was done.
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/AssembledRecording'
        '400':
          $ref: '#/components/responses/BadRequest'
        '401':
          $ref: '#/components/responses/Unauthorized'
        '411':
          $ref: '#/components/responses/LengthRequired'
        '413':
          $ref: '#/components/responses/PayloadTooLarge'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/InvalidInput'
        '500':
          $ref: '#/components/responses/InternalError'
components:
  securitySchemes:
    apiToken:
      type: http
      scheme: bearer
      description: |
        One of the server's API tokens (at least 16 printable characters), from `--token-file`
        (one a line), `HEXAGLIDE_API_TOKEN_FILE` or `HEXAGLIDE_API_TOKEN`. Required on every
        operation but getHealth when the server has tokens, which it must when it binds a
        non-loopback address; optional on loopback without tokens. Without it: 401.
  parameters:
    JobId:
      name: id
      in: path
      required: true
      description: |
        The job id as issued by POST (32 lowercase hex digits). Any other segment, or the id of
        a job of another kind, is 404.
      schema:
        type: string
      example: ea3561673c4cbe97e602a4f3a90acd9d
  headers:
    Location:
      description: Path of the job, /api/v1/<kind>/<id>.
      schema:
        type: string
    RetryAfter:
      description: Seconds to wait before submitting again (always 10).
      schema:
        type: integer
        minimum: 0
    WwwAuthenticate:
      description: The authentication scheme the server expects.
      schema:
        type: string
        const: Bearer
    ConnectionClose:
      description: The server closes the connection after a refused oversized body.
      schema:
        type: string
        const: close
  responses:
    BadRequest:
      description: |
        The body is not valid JSON, is nested deeper than 64 levels, or holds a number that
        overflows a double (InvalidInputProblem, pointer "" or the overflowing field); or the
        request was refused before routing (Problem): a `Transfer-Encoding` header, a non-numeric
        `Content-Length`, a `Host` that is not allowed, a target or header that is not UTF-8.
      content:
        application/problem+json:
          schema:
            anyOf:
              - $ref: '#/components/schemas/InvalidInputProblem'
              - $ref: '#/components/schemas/Problem'
          example:
            type: /problems/invalid-input
            title: Invalid input
            status: 400
            detail: "the document: not valid JSON: the document ends before it is complete at line 1, column 12 (byte 11) (got byte 11)"
            instance: /api/v1/ik
            errors:
              - pointer: ''
                value: byte 11
                reason: "not valid JSON: the document ends before it is complete at line 1, column 12 (byte 11)"
    Refused:
      description: |
        Refused before routing (for every method and path alike): a `Host` header that is not one
        of the server's allowed hosts, a request target or header value that is not valid UTF-8,
        a `Transfer-Encoding` header, or a `Content-Length` that is not a decimal number.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/host-not-allowed
            title: Host not allowed
            status: 400
            detail: this server answers to the Host names it was configured with (--allowed-hosts); the request's Host header names another
            instance: /api/v1/version
    Unauthorized:
      description: |
        The server has API tokens and the request has none, or one that is not the server's
        (`Authorization: Bearer <token>`, security scheme `apiToken`).
      headers:
        WWW-Authenticate:
          $ref: '#/components/headers/WwwAuthenticate'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/unauthorized
            title: Unauthorized
            status: 401
            detail: "send the API token as 'Authorization: Bearer <token>'"
            instance: /api/v1/version
    NotFound:
      description: No such resource (unknown preset, unknown job id, or no route at the path).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/not-found
            title: Not found
            status: 404
            detail: no job 0123 among studies
            instance: /api/v1/studies/0123
    LengthRequired:
      description: A POST without a Content-Length header (refused before routing).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/length-required
            title: Length required
            status: 411
            detail: a POST needs a Content-Length header
            instance: /api/v1/ik
    PayloadTooLarge:
      description: Content-Length above the payload limit (refused before the body is read).
      headers:
        Connection:
          $ref: '#/components/headers/ConnectionClose'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/payload-too-large
            title: Payload too large
            status: 413
            detail: the body has 99999999999 bytes; the limit is 8388608 bytes
            instance: /api/v1/ik
    UnsupportedMediaType:
      description: |
        The Content-Type is not application/json ("Unsupported media type"), or the request has a
        Content-Encoding header ("Content-Encoding not accepted", refused before routing).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/unsupported-media-type
            title: Unsupported media type
            status: 415
            detail: send the request body as application/json (got 'text/plain')
            instance: /api/v1/ik
    InvalidInput:
      description: The body is JSON but is refused; `errors` names the field.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/InvalidInputProblem'
          example:
            type: /problems/invalid-input
            title: Invalid input
            status: 422
            detail: '/poses/0/x: unknown field; expected one of: position_mm, rotation_deg (got 1)'
            instance: /api/v1/ik
            errors:
              - pointer: /poses/0/x
                value: '1'
                reason: 'unknown field; expected one of: position_mm, rotation_deg'
    QueueFull:
      description: The job queue is full; nothing was recorded. Retry after the given delay.
      headers:
        Retry-After:
          $ref: '#/components/headers/RetryAfter'
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/job-queue-full
            title: Job queue full
            status: 503
            detail: the server already holds 16 queued jobs; retry after 10 s
            instance: /api/v1/studies
    InternalError:
      description: An unexpected failure; the server log has the details, the body never does.
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/internal-error
            title: Internal error
            status: 500
            detail: the request failed unexpectedly; the server log has the details
            instance: /api/v1/ik
    JobAccepted:
      description: The job is recorded (durably) and queued.
      headers:
        Location:
          $ref: '#/components/headers/Location'
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/JobAccepted'
          example:
            id: ea3561673c4cbe97e602a4f3a90acd9d
            state: queued
            location: /api/v1/studies/ea3561673c4cbe97e602a4f3a90acd9d
            input_hash: c6082e89311faf6ca5200684d8e9fa47ee95b7bfb88437ecf5fa72b3c027b343
            seed: 1
    JobCancelled:
      description: The job was queued and is now cancelled.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/JobCancellation'
          example:
            id: 70ae6c35831e1d1f7149cbf405f0bd26
            state: cancelled
    JobCancelling:
      description: The job is running and has been asked to stop; poll it until it is cancelled.
      content:
        application/json:
          schema:
            $ref: '#/components/schemas/JobCancellation'
          example:
            id: 2e04c1af8b7e45c482a33ed052878d62
            state: cancelling
    JobFinished:
      description: The job has already ended (succeeded, failed, cancelled or interrupted).
      content:
        application/problem+json:
          schema:
            $ref: '#/components/schemas/Problem'
          example:
            type: /problems/job-already-finished
            title: Job already finished
            status: 409
            detail: job ea3561673c4cbe97e602a4f3a90acd9d is succeeded and can no longer be cancelled
            instance: /api/v1/studies/ea3561673c4cbe97e602a4f3a90acd9d
  schemas:
    # ---- service ----
    Health:
      type: object
      required: [status, queued_jobs, max_queued_jobs]
      properties:
        status:
          const: ok
        queued_jobs:
          type: integer
          minimum: 0
          description: Jobs waiting in the queue (running jobs not counted).
        max_queued_jobs:
          type: integer
          minimum: 0
          description: Queue capacity; a POST beyond it is 503.
    Version:
      type: object
      required: [library_version, api_version]
      properties:
        library_version:
          type: string
          description: The hexaglide library version (semantic version).
          examples: [0.1.0]
        api_version:
          const: v1
    PresetList:
      type: object
      required: [presets]
      properties:
        presets:
          type: array
          items:
            $ref: '#/components/schemas/Preset'
    Preset:
      type: object
      required: [name, description]
      properties:
        name:
          type: string
          examples: [paper-prototype]
        description:
          type: string
    # ---- vectors ----
    PositionMm:
      description: A point (x, y, z) in mm.
      type: array
      prefixItems:
        - {type: number, title: x_mm}
        - {type: number, title: y_mm}
        - {type: number, title: z_mm}
      minItems: 3
      maxItems: 3
    RotationDeg:
      description: Extrinsic x-y-z Euler angles (rx, ry, rz) in degrees; R_BP = Rz(rz)·Ry(ry)·Rx(rx).
      type: array
      prefixItems:
        - {type: number, title: rx_deg}
        - {type: number, title: ry_deg}
        - {type: number, title: rz_deg}
      minItems: 3
      maxItems: 3
    UnitVector:
      description: A direction (x, y, z) in the base frame B, of length 1 within 1e-6 (422 otherwise).
      type: array
      prefixItems:
        - {type: number, title: x}
        - {type: number, title: y}
        - {type: number, title: z}
      minItems: 3
      maxItems: 3
    JointVectorMm:
      description: Joint travels q (mm along each leg's axis), legs 0 to 5.
      type: array
      prefixItems:
        - {type: number, title: q0_mm}
        - {type: number, title: q1_mm}
        - {type: number, title: q2_mm}
        - {type: number, title: q3_mm}
        - {type: number, title: q4_mm}
        - {type: number, title: q5_mm}
      minItems: 6
      maxItems: 6
    # ---- geometry ----
    Pose:
      description: |
        A platform pose X_BP. In requests `rotation_deg` defaults to [0, 0, 0]; in responses both
        fields are always present (angles recovered with ry in [-90, 90] deg).
      type: object
      additionalProperties: false
      required: [position_mm]
      properties:
        position_mm:
          $ref: '#/components/schemas/PositionMm'
          description: The platform origin in the base frame B (mm).
        rotation_deg:
          $ref: '#/components/schemas/RotationDeg'
          default: [0, 0, 0]
    PoseEcho:
      description: 'A platform pose X_BP as the service writes it: both fields present, the angles recovered with ry in [-90, 90] deg.'
      type: object
      additionalProperties: false
      required: [position_mm, rotation_deg]
      properties:
        position_mm:
          $ref: '#/components/schemas/PositionMm'
          description: The platform origin in the base frame B (mm).
        rotation_deg:
          $ref: '#/components/schemas/RotationDeg'
    Leg:
      description: |
        One leg: a joint slides along the line through `base_anchor_mm` with unit direction
        `axis`; at travel q the joint is at base_anchor_mm + q·axis. A bar of length
        `bar_length_mm` links it to `platform_joint_mm` on the platform.
      type: object
      additionalProperties: false
      required: [base_anchor_mm, axis, platform_joint_mm, bar_length_mm, stroke_mm]
      properties:
        base_anchor_mm:
          $ref: '#/components/schemas/PositionMm'
          description: S_i, the joint's position at q = 0, in the base frame B (mm). No two legs may share it.
        axis:
          $ref: '#/components/schemas/UnitVector'
          description: s_i, the unit direction of positive travel, in B.
        platform_joint_mm:
          $ref: '#/components/schemas/PositionMm'
          description: P_i, the bar's platform joint in the platform frame P (mm). No two legs may share it.
        bar_length_mm:
          type: number
          exclusiveMinimum: 0
          description: L_i, the constant bar length (mm).
        stroke_mm:
          description: Allowed joint travel [min, max] in mm, min < max.
          type: array
          prefixItems:
            - {type: number, title: stroke_min_mm}
            - {type: number, title: stroke_max_mm}
          minItems: 2
          maxItems: 2
    Geometry:
      description: |
        A Hexaglide geometry: six legs, the home pose (its z is the elevation) and the IK branch.
        Beyond the schema the service checks that base anchors and platform joints are pairwise
        distinct (1e-6 mm) and that the home pose is reachable inside every stroke (422,
        pointer /home/position_mm). In responses `name` and `ik_branch` are always present.
      type: object
      additionalProperties: false
      required: [home, legs]
      properties:
        name:
          type: string
          default: ''
        ik_branch:
          description: |
            Which root of each leg's quadratic IK takes: platform_above_joints, q = s·a − sqrt(disc)
            (the joint below the platform, as in the prototype); platform_below_joints, q = s·a + sqrt(disc).
          type: string
          enum: [platform_above_joints, platform_below_joints]
          default: platform_above_joints
        home:
          $ref: '#/components/schemas/Pose'
        legs:
          type: array
          items:
            $ref: '#/components/schemas/Leg'
          minItems: 6
          maxItems: 6
    GeometryValidation:
      type: object
      required: [valid, geometry, home_q_mm, home_joints_B_mm, home_platform_joints_B_mm, home_conditioning]
      properties:
        home_joints_B_mm:
          description: The six joints (S_i + q_i·s_i) at the home pose, base frame (mm).
          type: array
          items: {$ref: '#/components/schemas/PositionMm'}
          minItems: 6
          maxItems: 6
        home_platform_joints_B_mm:
          description: The six platform joints at the home pose, base frame (mm).
          type: array
          items: {$ref: '#/components/schemas/PositionMm'}
          minItems: 6
          maxItems: 6
        valid:
          const: true
        geometry:
          $ref: '#/components/schemas/Geometry'
        home_q_mm:
          $ref: '#/components/schemas/JointVectorMm'
          description: Joint travels at the home pose (mm).
        home_conditioning:
          $ref: '#/components/schemas/Conditioning'
    Conditioning:
      description: Conditioning of the joint-to-platform map at one pose. `null` stands for infinite (singular).
      type: object
      required: [condition_number, horizontal_amplification, translational_gain]
      properties:
        condition_number:
          type: [number, 'null']
          description: σmax/σmin of J_q_x with its angular columns scaled by the mean platform-joint radius (dimensionless).
        horizontal_amplification:
          type: [number, 'null']
          description: Largest horizontal platform displacement per mm of a single joint error, max over legs (mm/mm).
        translational_gain:
          type: [number, 'null']
          description: Largest platform displacement per mm of joint error vector (spectral norm of the position rows of J_x_q, mm/mm).
    # ---- kinematics ----
    IkRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry`.
      required: [poses]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        poses:
          type: array
          items:
            $ref: '#/components/schemas/Pose'
          minItems: 1
          maxItems: 100000
        check_stroke:
          type: boolean
          default: true
          description: Also report a joint travel outside [stroke min, stroke max] as not reachable.
        include_conditioning:
          type: boolean
          default: false
          description: Add `conditioning` to every reachable result.
    IkResponse:
      type: object
      required: [results]
      properties:
        results:
          type: array
          description: One per request pose, in order.
          items:
            $ref: '#/components/schemas/IkResult'
    IkResult:
      description: One pose's answer, reachable or not (`reachable` says which).
      oneOf:
        - $ref: '#/components/schemas/IkReachable'
        - $ref: '#/components/schemas/IkUnreachable'
    IkReachable:
      type: object
      additionalProperties: false
      required: [reachable, q_mm]
      properties:
        reachable:
          const: true
        q_mm:
          $ref: '#/components/schemas/JointVectorMm'
          description: The joint travels (mm).
        conditioning:
          $ref: '#/components/schemas/Conditioning'
          description: Only when `include_conditioning` was true.
    IkUnreachable:
      type: object
      additionalProperties: false
      required: [reachable, failure]
      properties:
        reachable:
          const: false
        failure:
          $ref: '#/components/schemas/IkFailure'
    IkFailure:
      description: The first leg (0-based) that fails, and by how much (`kind` says how).
      oneOf:
        - $ref: '#/components/schemas/IkLegUnreachable'
        - $ref: '#/components/schemas/IkStrokeLimit'
      discriminator:
        propertyName: kind
        mapping:
          unreachable: '#/components/schemas/IkLegUnreachable'
          stroke_limit: '#/components/schemas/IkStrokeLimit'
    IkLegUnreachable:
      description: The bar cannot reach the pose.
      type: object
      additionalProperties: false
      required: [kind, leg, message, discriminant_mm2]
      properties:
        kind:
          const: unreachable
        leg:
          type: integer
          minimum: 0
          maximum: 5
        message:
          type: string
          examples: ['leg 2 has discriminant -12.5 mm^2 < 0 (bar too short to reach)']
        discriminant_mm2:
          type: number
          exclusiveMaximum: 0
          description: The negative discriminant (s·a)² − |a|² + L² (mm²).
    IkStrokeLimit:
      description: The travel the pose needs is outside the leg's stroke.
      type: object
      additionalProperties: false
      required: [kind, leg, message, q_mm, limit_mm]
      properties:
        kind:
          const: stroke_limit
        leg:
          type: integer
          minimum: 0
          maximum: 5
        message:
          type: string
          examples: ['leg 0 needs q = 221.744 mm, beyond the stroke limit 100 mm']
        q_mm:
          type: number
          description: The travel the pose needs (mm).
        limit_mm:
          type: number
          description: The stroke limit it passes (mm).
    FkRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry`.
      required: [joints_mm]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        joints_mm:
          type: array
          items:
            $ref: '#/components/schemas/JointVectorMm'
          minItems: 1
          maxItems: 100000
        initial_pose:
          $ref: '#/components/schemas/Pose'
          description: Newton's start pose for every joint vector; default the geometry's home.
        max_iterations:
          type: integer
          minimum: 1
          maximum: 1000
          default: 30
        include_conditioning:
          type: boolean
          default: false
          description: Add `conditioning` to every converged result.
    FkResponse:
      type: object
      required: [results]
      properties:
        results:
          type: array
          description: One per request joint vector, in order.
          items:
            $ref: '#/components/schemas/FkResult'
    FkResult:
      description: One joint vector's answer; `status` says why the solver stopped, the pose is given only when it converged.
      oneOf:
        - $ref: '#/components/schemas/FkConverged'
        - $ref: '#/components/schemas/FkNotConverged'
      discriminator:
        propertyName: status
        mapping:
          converged: '#/components/schemas/FkConverged'
          max_iterations: '#/components/schemas/FkNotConverged'
          singular: '#/components/schemas/FkNotConverged'
          other_branch: '#/components/schemas/FkNotConverged'
    FkConverged:
      type: object
      additionalProperties: false
      required: [status, iterations, residual_mm, pose]
      properties:
        status:
          const: converged
          description: The residual is within 1e-12 mm on the geometry's IK branch.
        iterations:
          type: integer
          minimum: 0
          description: Newton steps taken.
        residual_mm:
          type: number
          minimum: 0
          description: Max over legs of | |bar vector| − L_i | at the last iterate (mm).
        pose:
          $ref: '#/components/schemas/PoseEcho'
        conditioning:
          $ref: '#/components/schemas/Conditioning'
          description: Only when `include_conditioning` was true.
    FkNotConverged:
      type: object
      additionalProperties: false
      required: [status, iterations, residual_mm]
      properties:
        status:
          type: string
          enum: [max_iterations, singular, other_branch]
          description: |
            max_iterations: not within tolerance after max_iterations steps. singular: the
            constraint Jacobian lost rank or the iterate became non-finite. other_branch: converged
            onto the assembly mode the geometry's ik_branch excludes.
        iterations:
          type: integer
          minimum: 0
          description: Newton steps taken.
        residual_mm:
          type: [number, 'null']
          minimum: 0
          description: Max over legs of | |bar vector| − L_i | at the last iterate (mm); null if it was not finite.
    # ---- studies ----
    Tolerances:
      description: |
        Half-widths of the manufacturing tolerances; an absent field is 0 (that source disabled).
        In results every field is present.
      type: object
      additionalProperties: false
      properties:
        bar_length_mm:
          type: number
          minimum: 0
          default: 0
          description: Each bar length L_i ~ U(L − t, L + t).
        axis_position_mm:
          type: number
          minimum: 0
          default: 0
          description: Each base anchor coordinate + U(−t, t).
        axis_orientation_arcmin:
          type: number
          minimum: 0
          maximum: 5400
          default: 0
          description: Axis tilt ψ ~ U(0, t) with azimuth U(0, 360°); at most 90 deg.
        platform_joint_mm:
          type: number
          minimum: 0
          default: 0
          description: Each platform joint coordinate + U(−t, t).
        joint_zero_offset_mm:
          type: number
          minimum: 0
          default: 0
          description: Each joint's zero + U(−t, t).
    GridAxis:
      description: |
        Values min, min + step, ... up to max (within 1e-9·step), in the unit of the axis name
        (mm). `step` may be left out only when max equals min. max < min is 422.
      type: object
      additionalProperties: false
      required: [min, max]
      properties:
        min:
          type: number
        max:
          type: number
        step:
          type: number
          exclusiveMinimum: 0
    WorkspaceGrid:
      description: A Cartesian grid of platform positions at one rotation; x fastest, then y, then z. At most 1000000 poses.
      type: object
      additionalProperties: false
      required: [x_mm, y_mm, z_mm]
      properties:
        x_mm:
          $ref: '#/components/schemas/GridAxis'
        y_mm:
          $ref: '#/components/schemas/GridAxis'
        z_mm:
          $ref: '#/components/schemas/GridAxis'
        rotation_deg:
          $ref: '#/components/schemas/RotationDeg'
          default: [0, 0, 0]
          description: The rotation of every grid pose.
    Workspace:
      description: The poses a study covers; exactly one of `grid` and `poses`.
      type: object
      additionalProperties: false
      oneOf:
        - required: [grid]
        - required: [poses]
      properties:
        grid:
          $ref: '#/components/schemas/WorkspaceGrid'
        poses:
          type: array
          items:
            $ref: '#/components/schemas/Pose'
          minItems: 1
          maxItems: 1000000
    StudyRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry`.
      required: [tolerances, workspace]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        workspace:
          $ref: '#/components/schemas/Workspace'
        samples_per_pose:
          $ref: '#/components/schemas/SamplesPerPose'
        seed:
          $ref: '#/components/schemas/Seed'
        z_reference:
          $ref: '#/components/schemas/ZReference'
        threads:
          $ref: '#/components/schemas/Threads'
    SamplesPerPose:
      description: Monte Carlo samples (sampled geometries) per workspace pose.
      type: integer
      minimum: 1
      maximum: 1000000
      default: 100
    Seed:
      description: |
        Seed of the random streams (one per pose and sample index, so the result does not depend
        on the thread count). Integers up to 2^53; a float with an integral value is accepted.
      type: integer
      minimum: 0
      maximum: 9007199254740992
      default: 1
    ZReference:
      description: |
        What the z deviation is measured from: nominal, |z − z_nominal| (correct); first_sample,
        |z − z of sample 0 at the pose| (the paper authors' notebook).
      type: string
      enum: [nominal, first_sample]
      default: nominal
    Threads:
      description: Worker threads for the study; 0 uses all cores. Results do not depend on it.
      type: integer
      minimum: 0
      maximum: 1024
      default: 0
    Components6:
      description: |
        A six-component pose deviation: dx, dy, dz of the platform origin in mm and the extrinsic
        Euler angle deviations rx, ry, rz in degrees.
      type: object
      required: [dx_mm, dy_mm, dz_mm, rx_deg, ry_deg, rz_deg]
      properties:
        dx_mm: {type: number}
        dy_mm: {type: number}
        dz_mm: {type: number}
        rx_deg: {type: number}
        ry_deg: {type: number}
        rz_deg: {type: number}
    Statistics:
      description: Statistics of a field over the workspace poses (sample standard deviation, N − 1; 0 for one pose).
      type: object
      required: [max, mean, s]
      properties:
        max: {type: number}
        mean: {type: number}
        s: {type: number}
    PaperTables:
      type: object
      required: [source, preset, samples_per_pose, z_reference, workspace, tables]
      properties:
        source: {type: string, description: The paper.}
        preset: {const: paper-prototype}
        samples_per_pose: {type: integer}
        z_reference: {const: first_sample}
        workspace:
          $ref: '#/components/schemas/Workspace'
        tables:
          type: object
          additionalProperties: false
          required: [bar_length, axis_position, axis_orientation, combined]
          properties:
            bar_length: {$ref: '#/components/schemas/PaperTable'}
            axis_position: {$ref: '#/components/schemas/PaperTable'}
            axis_orientation: {$ref: '#/components/schemas/PaperTable'}
            combined: {$ref: '#/components/schemas/PaperTable'}
    PaperTable:
      type: object
      required: [title, tolerances, dx_mm, dy_mm, dz_mm, rx_deg, ry_deg, rz_deg]
      properties:
        title: {type: string}
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        dx_mm: {$ref: '#/components/schemas/Statistics'}
        dy_mm: {$ref: '#/components/schemas/Statistics'}
        dz_mm: {$ref: '#/components/schemas/Statistics'}
        rx_deg: {$ref: '#/components/schemas/Statistics'}
        ry_deg: {$ref: '#/components/schemas/Statistics'}
        rz_deg: {$ref: '#/components/schemas/Statistics'}
    ComponentStatistics:
      description: Statistics per pose component, units as the component names (mm, deg).
      type: object
      required: [dx_mm, dy_mm, dz_mm, rx_deg, ry_deg, rz_deg]
      properties:
        dx_mm:
          $ref: '#/components/schemas/Statistics'
        dy_mm:
          $ref: '#/components/schemas/Statistics'
        dz_mm:
          $ref: '#/components/schemas/Statistics'
        rx_deg:
          $ref: '#/components/schemas/Statistics'
        ry_deg:
          $ref: '#/components/schemas/Statistics'
        rz_deg:
          $ref: '#/components/schemas/Statistics'
    FirstOrderPose:
      description: First-order propagation of the tolerances through J_x_params at one pose.
      type: object
      required: [worst_case, rms, worst_case_horizontal_mm, horizontal_amplification, singular]
      properties:
        worst_case:
          $ref: '#/components/schemas/Components6'
          description: Interval bound per component over the tolerance set (non-negative).
        rms:
          $ref: '#/components/schemas/Components6'
          description: RMS per component for the study's distributions.
        worst_case_horizontal_mm:
          type: number
          minimum: 0
          description: Worst-case horizontal deviation max |(dx, dy)| over the tolerance set (mm).
        horizontal_amplification:
          type: number
          minimum: 0
          description: worst_case_horizontal_mm ÷ the largest enabled length tolerance (mm/mm); 0 if none.
        singular:
          type: boolean
          description: The constraint Jacobian is singular here; the other fields are then 0.
    FirstOrderSummary:
      description: First-order results over the workspace.
      type: object
      required: [worst_case_statistics, horizontal_amplification]
      properties:
        worst_case_statistics:
          $ref: '#/components/schemas/ComponentStatistics'
        horizontal_amplification:
          $ref: '#/components/schemas/Statistics'
          description: Statistics of the per-pose horizontal_amplification (mm/mm).
    PoseStudy:
      description: One workspace pose of a study (the nominal pose's fields, then its results).
      type: object
      required: [position_mm, rotation_deg, max_abs_deviation, worst_sample, worst_sample_deviation, failed_samples,
                 first_order]
      properties:
        position_mm:
          $ref: '#/components/schemas/PositionMm'
          description: The nominal platform origin in B (mm).
        rotation_deg:
          $ref: '#/components/schemas/RotationDeg'
        max_abs_deviation:
          $ref: '#/components/schemas/Components6'
          description: Max over the converged samples of |deviation| per component.
        worst_sample:
          type: integer
          minimum: -1
          description: Index of the sample with the largest horizontal deviation sqrt(dx² + dy²); −1 if no sample converged.
        worst_sample_deviation:
          $ref: '#/components/schemas/Components6'
          description: That sample's signed deviation.
        failed_samples:
          type: integer
          minimum: 0
          description: Samples whose FK did not converge (left out of the maxima).
        first_order:
          $ref: '#/components/schemas/FirstOrderPose'
        # Issue 14: what a designer reads a map for, beside the speckled maximum.
        mean_abs_deviation:
          $ref: '#/components/schemas/Components6'
          description: Mean over the converged samples of |deviation| per component.
        quantile_abs_deviation:
          description: |
            The `sampling.quantile` of |deviation| per component over the converged samples
            (nearest rank) and the order statistics that enclose it with `sampling.confidence`
            whatever the distribution (null where the samples are too few for that side).
          type: object
          required: [estimate, low, high]
          properties:
            estimate:
              $ref: '#/components/schemas/Components6'
            low:
              $ref: '#/components/schemas/NullableComponents6'
            high:
              $ref: '#/components/schemas/NullableComponents6'
    NullableComponents6:
      description: Components6 where a component may be null (not available from the samples taken).
      type: object
      required: [dx_mm, dy_mm, dz_mm, rx_deg, ry_deg, rz_deg]
      properties:
        dx_mm: {type: [number, 'null']}
        dy_mm: {type: [number, 'null']}
        dz_mm: {type: [number, 'null']}
        rx_deg: {type: [number, 'null']}
        ry_deg: {type: [number, 'null']}
        rz_deg: {type: [number, 'null']}
    StudySampling:
      description: The per-pose quantile reported beside the maximum, and how many samples make the maximum trustworthy.
      type: object
      required: [quantile, confidence, samples_for_max_to_bound_quantile]
      properties:
        quantile: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        samples_for_max_to_bound_quantile:
          type: integer
          minimum: 1
          description: |
            The fewest samples per pose for which the per-pose maximum is at least the quantile
            with the stated confidence, whatever the distribution (Wilks: 1 − quantile^n ≥ confidence).
    StudyResult:
      description: |
        Everything needed to reproduce and read a study: the options echoed, statistics over the
        workspace, per-pose fields and worst samples, and the first-order bounds. `input_hash`
        is added in a job's `result` (not inside an evaluation's candidates).
      type: object
      required: [library_version, geometry_name, seed, samples_per_pose, z_reference, tolerances, grid_shape,
                 statistics, failed_samples, cancelled, poses, first_order]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        seed:
          $ref: '#/components/schemas/Seed'
        samples_per_pose:
          $ref: '#/components/schemas/SamplesPerPose'
        z_reference:
          $ref: '#/components/schemas/ZReference'
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        grid_shape:
          description: (nx, ny, nz) for a grid workspace (x fastest); (number of poses, 1, 1) for a pose list.
          type: array
          prefixItems:
            - {type: integer, minimum: 1, title: nx}
            - {type: integer, minimum: 1, title: ny}
            - {type: integer, minimum: 1, title: nz}
          minItems: 3
          maxItems: 3
        statistics:
          $ref: '#/components/schemas/ComponentStatistics'
          description: Statistics over the poses of max_abs_deviation.
        failed_samples:
          type: integer
          minimum: 0
          description: Sum of the poses' failed_samples.
        cancelled:
          type: boolean
          description: Always false in a delivered result (a cancelled job has no result).
        poses:
          type: array
          description: In workspace order.
          items:
            $ref: '#/components/schemas/PoseStudy'
        first_order:
          $ref: '#/components/schemas/FirstOrderSummary'
        sampling:
          $ref: '#/components/schemas/StudySampling'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    # ---- evaluations ----
    Candidate:
      type: object
      additionalProperties: false
      description: |
        One candidate geometry, exactly one of `preset` and `geometry`. `name` defaults to the
        geometry's name, or "candidate <index>" if that is empty.
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        name:
          type: string
        preset:
          type: string
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
    EvaluationRequest:
      type: object
      additionalProperties: false
      required: [candidates, tolerances, workspace]
      properties:
        candidates:
          type: array
          items:
            $ref: '#/components/schemas/Candidate'
          minItems: 1
          maxItems: 4096
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        workspace:
          $ref: '#/components/schemas/Workspace'
        samples_per_pose:
          $ref: '#/components/schemas/SamplesPerPose'
        seed:
          $ref: '#/components/schemas/Seed'
        z_reference:
          $ref: '#/components/schemas/ZReference'
        threads:
          $ref: '#/components/schemas/Threads'
    CandidateEvaluation:
      description: |
        One candidate's evaluation. When some workspace pose is unreachable: first_unreachable_pose
        and first_failure, no study. When all are reachable: min_stroke_margin_mm, the
        conditioning maxima, the horizontal maxima and the full study.
      type: object
      required: [index, name, geometry, reachable, unreachable_poses, evaluated, rank]
      properties:
        index:
          type: integer
          minimum: 0
          description: Position in the request's candidates.
        name:
          type: string
        geometry:
          $ref: '#/components/schemas/Geometry'
        reachable:
          type: boolean
          description: Every workspace pose is reachable inside the strokes.
        unreachable_poses:
          type: integer
          minimum: 0
        evaluated:
          type: boolean
          description: The study was run.
        rank:
          type: [integer, "null"]
          minimum: 1
          description: 1 for the best evaluated candidate; null for candidates that were not evaluated (unreachable), which come last in `ranking`, in input order.
        first_unreachable_pose:
          type: integer
          minimum: 0
          description: Index of the first unreachable workspace pose (only when not reachable).
        first_failure:
          type: string
          description: Why that pose is unreachable (only when not reachable).
        min_stroke_margin_mm:
          type: number
          minimum: 0
          description: Smallest distance of any joint travel to its stroke limits over the workspace (mm; only when reachable).
        max_condition_number:
          type: [number, 'null']
          description: Max over the workspace of Conditioning.condition_number; null for infinite (only when evaluated).
        max_joint_error_amplification:
          type: [number, 'null']
          description: Max over the workspace of Conditioning.horizontal_amplification (mm/mm); null for infinite (only when evaluated).
        monte_carlo_max_horizontal_mm:
          type: number
          minimum: 0
          description: Max over the poses of the worst sample's |(dx, dy)| (mm; only when evaluated). The ranking key.
        first_order_max_horizontal_mm:
          type: number
          minimum: 0
          description: Max over the poses of the first-order worst-case horizontal bound (mm; only when evaluated). The tie-break.
        study:
          $ref: '#/components/schemas/StudyResult'
          description: The full study of this candidate (only when evaluated).
    EvaluationResult:
      type: object
      required: [library_version, seed, samples_per_pose, z_reference, tolerances, ranking, ranked_by, candidates]
      properties:
        library_version:
          type: string
        seed:
          $ref: '#/components/schemas/Seed'
        samples_per_pose:
          $ref: '#/components/schemas/SamplesPerPose'
        z_reference:
          $ref: '#/components/schemas/ZReference'
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        ranking:
          description: Candidate indices, best first.
          type: array
          items:
            type: integer
            minimum: 0
        ranked_by:
          const: monte_carlo_max_horizontal_mm
        candidates:
          type: array
          description: In request order.
          items:
            $ref: '#/components/schemas/CandidateEvaluation'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    # ---- motions ----
    MoveSpace:
      description: |
        joint: the joints are blended from IK(start) to IK(goal) and each sample's pose is solved
        by FK (the platform path may bend); task: the pose follows the straight segment and the
        rotation geodesic, the joints by IK.
      type: string
      enum: [joint, task]
      default: joint
    JointBlend:
      description: |
        How the joints (joint space) or the line parameter (task space) run over the time
        fraction s ∈ [0, 1]. linear: q(s) = (1 − s)·q0 + s·q1. smoothstep: s replaced by
        3s² − 2s³ (zero velocity at both ends). equal_velocity: every joint runs at the same
        speed and stops when it arrives (the longest travel sets the duration); joint space only.
      type: string
      enum: [linear, smoothstep, equal_velocity]
      default: linear
    MotionSteps:
      description: Intervals of a move; its samples are at s = k/steps, k = 0..steps.
      type: integer
      minimum: 1
      maximum: 100000
    FkMaxIterations:
      description: Newton steps allowed per FK solve.
      type: integer
      minimum: 1
      maximum: 1000
      default: 30
    MotionFailure:
      description: Where and why a move stopped; `ik` for the *_unreachable statuses, `fk_status` and `residual_mm` for fk_failed.
      oneOf:
        - $ref: '#/components/schemas/MotionIkFailure'
        - $ref: '#/components/schemas/MotionFkFailure'
    MotionIkFailure:
      type: object
      additionalProperties: false
      required: [sample, ik]
      properties:
        sample:
          $ref: '#/components/schemas/MotionFailureSample'
        ik:
          $ref: '#/components/schemas/IkFailure'
    MotionFkFailure:
      type: object
      additionalProperties: false
      required: [sample, fk_status, residual_mm]
      properties:
        sample:
          $ref: '#/components/schemas/MotionFailureSample'
        fk_status:
          type: string
          enum: [max_iterations, singular, other_branch]
          description: Why Newton stopped (see FkNotConverged.status).
        residual_mm:
          type: [number, 'null']
          minimum: 0
          description: FK residual at the last iterate (mm); null if it was not finite.
    MotionFailureSample:
      type: integer
      minimum: 0
      description: Index k of the failing sample (0 for the start, steps for the goal).
    DeviationVectorMm:
      description: A deviation vector (dx, dy, dz) in the base frame B, in mm.
      type: array
      prefixItems:
        - {type: number, title: dx_mm}
        - {type: number, title: dy_mm}
        - {type: number, title: dz_mm}
      minItems: 3
      maxItems: 3
    PathDeviation:
      description: |
        How far a sampled path strays from the straight segment [p0, p1] between its ends. For a
        sample at p, the nearest point of the segment is p0 + τ·(p1 − p0), τ clamped to [0, 1]
        (τ = 0 when p0 = p1); the deviation vector is p minus that point. The rotation deviation
        is the angle between the sample's rotation and the rotation geodesic at the same τ (at
        the time fraction s for a pure rotation).
      type: object
      required: [max_mm, vector_mm, sample, time_fraction, segment_fraction, position_mm, max_horizontal_mm,
                 max_vertical_mm, max_rotation_deg]
      properties:
        max_mm:
          type: number
          minimum: 0
          description: Largest |deviation vector| over the samples (mm).
        vector_mm:
          $ref: '#/components/schemas/DeviationVectorMm'
          description: The deviation vector at that sample.
        sample:
          type: integer
          minimum: 0
          description: Its index (the first, if several are equally far).
        time_fraction:
          type: number
          minimum: 0
          maximum: 1
          description: Its time fraction s.
        segment_fraction:
          type: number
          minimum: 0
          maximum: 1
          description: Its τ, where along the segment it is closest.
        position_mm:
          $ref: '#/components/schemas/PositionMm'
          description: Its platform position in B.
        max_horizontal_mm:
          type: number
          minimum: 0
          description: Largest |(dx, dy)| over the samples (mm).
        max_vertical_mm:
          type: number
          minimum: 0
          description: Largest |dz| over the samples (mm).
        max_rotation_deg:
          type: number
          minimum: 0
          description: Largest rotation deviation over the samples (deg).
    MotionSample:
      description: One sample of a move.
      type: object
      required: [time_fraction, q_mm, position_mm, rotation_deg, fk_iterations]
      properties:
        time_fraction:
          type: number
          minimum: 0
          maximum: 1
          description: s = k/steps.
        q_mm:
          $ref: '#/components/schemas/JointVectorMm'
        position_mm:
          $ref: '#/components/schemas/PositionMm'
          description: The platform origin in B (mm).
        rotation_deg:
          $ref: '#/components/schemas/RotationDeg'
        fk_iterations:
          type: integer
          minimum: 0
          description: Newton steps of this sample's FK (0 for the start and for IK samples).
    MotionRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry`. The `equal_velocity` blend is refused with `space` task (422 at /blend).
      required: [goal]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        start:
          $ref: '#/components/schemas/Pose'
          description: The pose the move starts from; default the geometry's home.
        goal:
          $ref: '#/components/schemas/Pose'
        space:
          $ref: '#/components/schemas/MoveSpace'
        blend:
          $ref: '#/components/schemas/JointBlend'
        steps:
          $ref: '#/components/schemas/MotionSteps'
          default: 50
        check_stroke:
          type: boolean
          default: true
          description: Joint space, start and goal must lie inside the strokes (every blended joint vector then does); task space, every sample.
        max_iterations:
          $ref: '#/components/schemas/FkMaxIterations'
    MotionResult:
      description: |
        The request echoed (`start` defaulted, poses as the service reads them), the status and,
        when not ok, `reason` and `failure`; the samples: all steps + 1 when ok, those before the
        failing sample for fk_failed and pose_unreachable, none when the start or the goal is
        unreachable (both are checked before any sample); `deviation` only when ok.
      oneOf:
        - $ref: '#/components/schemas/MotionCompleted'
        - $ref: '#/components/schemas/MotionStopped'
      discriminator:
        propertyName: status
        mapping:
          ok: '#/components/schemas/MotionCompleted'
          start_unreachable: '#/components/schemas/MotionStopped'
          goal_unreachable: '#/components/schemas/MotionStopped'
          pose_unreachable: '#/components/schemas/MotionStopped'
          fk_failed: '#/components/schemas/MotionStopped'
    MotionCompleted:
      description: A move that ran to its goal, with its deviation from the start–goal segment.
      allOf:
        - $ref: '#/components/schemas/MotionEcho'
        - type: object
          required: [status, deviation]
          properties:
            status:
              const: ok
              description: Every sample was computed.
            deviation:
              $ref: '#/components/schemas/PathDeviation'
    MotionStopped:
      description: A move that stopped, with where and why.
      allOf:
        - $ref: '#/components/schemas/MotionEcho'
        - type: object
          required: [status, reason, failure]
          properties:
            status:
              type: string
              enum: [start_unreachable, goal_unreachable, pose_unreachable, fk_failed]
              description: |
                start_unreachable, goal_unreachable: IK of the start or goal pose failed
                (`failure.ik` says which leg and by how much). pose_unreachable (task space): IK of
                an intermediate sample failed. fk_failed (joint space): FK of a sample did not
                converge (`failure.fk_status`, `failure.residual_mm`).
            reason:
              type: string
              description: 'E.g. "goal pose unreachable: leg 0 has discriminant -167850 mm^2 < 0 (bar too short to reach)".'
            failure:
              $ref: '#/components/schemas/MotionFailure'
    MotionEcho:
      description: What every move's answer has; MotionCompleted and MotionStopped add the status and its fields.
      type: object
      required: [library_version, geometry_name, space, blend, steps, start, goal, samples]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        space:
          $ref: '#/components/schemas/MoveSpace'
        blend:
          $ref: '#/components/schemas/JointBlend'
        steps:
          $ref: '#/components/schemas/MotionSteps'
        start:
          $ref: '#/components/schemas/PoseEcho'
        goal:
          $ref: '#/components/schemas/PoseEcho'
        samples:
          type: array
          items:
            allOf:
              - $ref: '#/components/schemas/MotionSample'
              - type: object
                required: [deviation_mm]
                properties:
                  deviation_mm:
                    $ref: '#/components/schemas/DeviationVectorMm'
                    description: The sample's deviation vector from the start–goal segment.
    SpiralRequest:
      type: object
      additionalProperties: false
      description: |
        Exactly one of `preset` and `geometry`. max_radius_mm must be at least step_mm (within
        1e-9 relative, 422 at /max_radius_mm).
      required: [step_mm, max_radius_mm]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        center:
          $ref: '#/components/schemas/Pose'
          description: The spiral's center (its position) and the platform's rotation throughout; default the geometry's home.
        step_mm:
          type: number
          exclusiveMinimum: 0
          description: The spacing of the spiral's rings (mm).
        max_radius_mm:
          type: number
          exclusiveMinimum: 0
          description: The half-width of the square the spiral covers (mm), at least step_mm.
        direction:
          type: string
          enum: [ccw, cw]
          default: ccw
          description: The turn seen from above (looking down −z of B); ccw turns left after each leg.
        start_direction:
          type: string
          enum: ['+x', '+y', '-x', '-y']
          default: '+x'
          description: The first leg's direction, along an axis of the spiral frame.
        yaw_deg:
          type: number
          default: 0
          description: The spiral frame's rotation about B's z (deg).
        blend:
          $ref: '#/components/schemas/JointBlend'
        steps_per_leg:
          $ref: '#/components/schemas/MotionSteps'
          default: 20
        check_stroke:
          type: boolean
          default: true
          description: Every corner must lie inside the strokes.
        max_iterations:
          $ref: '#/components/schemas/FkMaxIterations'
    SpiralLeg:
      description: One executed leg, a joint-space move from corner `leg` to corner `leg` + 1.
      type: object
      required: [leg, from_mm, to_mm, length_mm, deviation, samples]
      properties:
        leg:
          type: integer
          minimum: 0
        from_mm:
          $ref: '#/components/schemas/PositionMm'
        to_mm:
          $ref: '#/components/schemas/PositionMm'
        length_mm:
          type: number
          minimum: 0
        deviation:
          $ref: '#/components/schemas/PathDeviation'
          description: Against this leg's ideal segment (over the samples that ran, for a failed leg).
        samples:
          type: array
          description: steps_per_leg + 1, or those before the failure on a failed leg.
          items:
            $ref: '#/components/schemas/MotionSample'
    SpiralResult:
      description: |
        The request echoed, the ideal corners, the legs that ran and the largest deviation.
        When not ok: `reason`, `failure` and `failed_leg`: −1 for start_unreachable (the center),
        k for goal_unreachable (corner k + 1; the legs before it ran) and for fk_failed (the last
        entry of `legs`, with the samples before the failure).
      oneOf:
        - $ref: '#/components/schemas/SpiralCompleted'
        - $ref: '#/components/schemas/SpiralStopped'
      discriminator:
        propertyName: status
        mapping:
          ok: '#/components/schemas/SpiralCompleted'
          start_unreachable: '#/components/schemas/SpiralStopped'
          goal_unreachable: '#/components/schemas/SpiralStopped'
          fk_failed: '#/components/schemas/SpiralStopped'
    SpiralCompleted:
      description: A spiral that ran every leg.
      allOf:
        - $ref: '#/components/schemas/SpiralEcho'
        - type: object
          required: [status]
          properties:
            status:
              const: ok
    SpiralStopped:
      description: A spiral that stopped, with where and why.
      allOf:
        - $ref: '#/components/schemas/SpiralEcho'
        - type: object
          required: [status, reason, failure, failed_leg]
          properties:
            status:
              type: string
              enum: [start_unreachable, goal_unreachable, fk_failed]
              description: As a move's (MotionStopped); a spiral has no pose_unreachable.
            reason:
              type: string
              description: Prefixed "corner <k>:" (goal_unreachable) or "leg <k>:" (fk_failed).
            failed_leg:
              type: integer
              minimum: -1
            failure:
              $ref: '#/components/schemas/MotionFailure'
    SpiralEcho:
      description: What every spiral's answer has; SpiralCompleted and SpiralStopped add the status and its fields.
      type: object
      required: [library_version, geometry_name, center, step_mm, max_radius_mm, direction, start_direction, yaw_deg,
                 blend, steps_per_leg, corners_mm, legs, max_deviation]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        center:
          $ref: '#/components/schemas/PoseEcho'
        step_mm:
          type: number
          exclusiveMinimum: 0
        max_radius_mm:
          type: number
          exclusiveMinimum: 0
        direction:
          type: string
          enum: [ccw, cw]
        start_direction:
          type: string
          enum: ['+x', '+y', '-x', '-y']
        yaw_deg:
          type: number
        blend:
          $ref: '#/components/schemas/JointBlend'
        steps_per_leg:
          $ref: '#/components/schemas/MotionSteps'
        corners_mm:
          type: array
          description: The ideal spiral's corners in B (mm), the center first (4m + 2 of them).
          minItems: 2
          items:
            $ref: '#/components/schemas/PositionMm'
        legs:
          type: array
          items:
            $ref: '#/components/schemas/SpiralLeg'
        max_deviation:
          description: The largest deviation over the legs that ran, with its leg; null if no leg ran.
          oneOf:
            - type: 'null'
            - allOf:
                - $ref: '#/components/schemas/PathDeviation'
                - type: object
                  required: [leg]
                  properties:
                    leg:
                      type: integer
                      minimum: 0
    # ---- maps ----
    MapRequest:
      type: object
      additionalProperties: false
      description: |
        Exactly one of `preset` and `geometry`. `start`, `blends`, `steps` and `max_iterations`
        belong to a deviation map only; a conditioning request with any of them is 422 at the
        field.
      required: [kind, workspace]
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        kind:
          type: string
          enum: [deviation, conditioning]
        workspace:
          $ref: '#/components/schemas/Workspace'
          description: The goals (deviation) or the evaluated poses (conditioning); not required to be reachable.
        check_stroke:
          type: boolean
          default: true
          description: Points (and the deviation start) beyond a stroke count as unreachable.
        threads:
          $ref: '#/components/schemas/Threads'
        start:
          $ref: '#/components/schemas/Pose'
          description: Deviation only, the start of every move; default the geometry's home.
        blends:
          description: Deviation only, the blends mapped, each at most once; default all three.
          type: array
          items:
            $ref: '#/components/schemas/JointBlend'
          minItems: 1
          maxItems: 3
          uniqueItems: true
          default: [linear, smoothstep, equal_velocity]
        steps:
          $ref: '#/components/schemas/MotionSteps'
          default: 50
          description: Deviation only, the intervals of every move.
        max_iterations:
          $ref: '#/components/schemas/FkMaxIterations'
          description: Deviation only.
    GridShape:
      description: (nx, ny, nz) for a grid workspace (x fastest); (number of poses, 1, 1) for a pose list.
      type: array
      prefixItems:
        - {type: integer, minimum: 1, title: nx}
        - {type: integer, minimum: 1, title: ny}
        - {type: integer, minimum: 1, title: nz}
      minItems: 3
      maxItems: 3
    DeviationMapSummary:
      description: Over the goals whose move succeeded, for one blend.
      type: object
      required: [ok_points, failed_points, max_mm, max_index, max_goal_mm, mean_mm, max_horizontal_mm, max_vertical_mm]
      properties:
        ok_points:
          type: integer
          minimum: 0
        failed_points:
          type: integer
          minimum: 0
        max_mm:
          type: number
          minimum: 0
          description: The largest per-goal max_mm (0 if no goal succeeded).
        max_index:
          type: integer
          minimum: -1
          description: Its goal index (the first if tied); −1 if no goal succeeded.
        max_goal_mm:
          description: That goal's position; null if no goal succeeded.
          oneOf:
            - $ref: '#/components/schemas/PositionMm'
            - type: 'null'
        mean_mm:
          type: number
          minimum: 0
          description: Mean of the per-goal max_mm (0 if no goal succeeded).
        max_horizontal_mm:
          type: number
          minimum: 0
        max_vertical_mm:
          type: number
          minimum: 0
    DeviationMapBlend:
      description: |
        One blend's map: the summary, then per goal (in workspace order) the fields of its move's
        PathDeviation, each null where the move failed (those goals are listed in `failures`).
      type: object
      required: [summary, max_mm, vector_mm, max_horizontal_mm, max_vertical_mm, max_rotation_deg, time_fraction,
                 sample, failures]
      properties:
        summary:
          $ref: '#/components/schemas/DeviationMapSummary'
        max_mm:
          type: array
          items: {type: [number, 'null'], minimum: 0}
        vector_mm:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/DeviationVectorMm'
              - type: 'null'
        max_horizontal_mm:
          type: array
          items: {type: [number, 'null'], minimum: 0}
        max_vertical_mm:
          type: array
          items: {type: [number, 'null'], minimum: 0}
        max_rotation_deg:
          type: array
          items: {type: [number, 'null'], minimum: 0}
        time_fraction:
          type: array
          items: {type: [number, 'null'], minimum: 0, maximum: 1}
        sample:
          type: array
          items: {type: [integer, 'null'], minimum: 0}
        failures:
          type: array
          items:
            type: object
            required: [index, status, reason]
            properties:
              index:
                type: integer
                minimum: 0
                description: The goal index.
              status:
                type: string
                enum: [goal_unreachable, fk_failed]
              reason:
                type: string
    DeviationMapResult:
      description: |
        A deviation map as delivered in a job's `result` (a cancelled job has none). status ok:
        `by_blend` has one entry per requested blend. status start_unreachable: `reason` says why,
        `by_blend` is empty.
      type: object
      required: [library_version, geometry_name, kind, status, start, steps, grid_shape, positions_mm, rotations_deg,
                 by_blend]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        kind:
          const: deviation
        status:
          type: string
          enum: [ok, start_unreachable]
        reason:
          type: string
          description: Only when not ok.
        start:
          $ref: '#/components/schemas/PoseEcho'
        steps:
          $ref: '#/components/schemas/MotionSteps'
        grid_shape:
          $ref: '#/components/schemas/GridShape'
        positions_mm:
          type: array
          description: The goals' positions, in workspace order.
          items:
            $ref: '#/components/schemas/PositionMm'
        rotations_deg:
          type: array
          description: The goals' rotations, in workspace order.
          items:
            $ref: '#/components/schemas/RotationDeg'
        by_blend:
          type: object
          propertyNames:
            enum: [linear, smoothstep, equal_velocity]
          additionalProperties:
            $ref: '#/components/schemas/DeviationMapBlend'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    ConditioningMapColumn:
      description: One value per workspace point, in workspace order; null where the point is unreachable or the value is not finite (a singularity).
      type: array
      items:
        type: [number, 'null']
    FieldRange:
      description: |
        A field's range over the reachable points (the first index if tied); null for a value
        that is not finite. With no reachable point: min, max and mean 0 and both indices −1.
      type: object
      required: [min, max, mean, min_index, max_index]
      properties:
        min: {type: [number, 'null']}
        max: {type: [number, 'null']}
        mean: {type: [number, 'null']}
        min_index: {type: integer, minimum: -1}
        max_index: {type: integer, minimum: -1}
    ConditioningMapResult:
      description: |
        A conditioning map as delivered in a job's `result` (a cancelled job has none). J_x_q maps
        joint displacements (mm) to the platform twist; ρ is the mean platform-joint radius.
      type: object
      required: [library_version, geometry_name, kind, status, grid_shape, positions_mm, rotations_deg,
                 reachable_points, global_conditioning_index, fields, statistics, failures]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        kind:
          const: conditioning
        status:
          const: ok
        grid_shape:
          $ref: '#/components/schemas/GridShape'
        positions_mm:
          type: array
          items:
            $ref: '#/components/schemas/PositionMm'
        rotations_deg:
          type: array
          items:
            $ref: '#/components/schemas/RotationDeg'
        reachable_points:
          type: integer
          minimum: 0
        global_conditioning_index:
          type: number
          minimum: 0
          maximum: 1
          description: Gosselin & Angeles' GCI, the mean of 1/κ over the reachable points (0 if none).
        fields:
          type: object
          required: [condition_number, inverse_condition_number, manipulability, horizontal_amplification,
                     vertical_amplification, horizontal_worst_case, vertical_worst_case, nonlinearity_index,
                     curvature_per_mm]
          properties:
            condition_number:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: κ = σmax/σmin of diag(I, ρ·I)·J_x_q (≥ 1; null at a singularity).
            inverse_condition_number:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: 1/κ ∈ [0, 1], 0 at a singularity.
            manipulability:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: Yoshikawa's |det| of the scaled J_x_q (dimensionless), 0 at a singularity.
            horizontal_amplification:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: max_i |∂p_xy/∂q_i| (mm/mm), the worst single joint error.
            vertical_amplification:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: max_i |∂p_z/∂q_i| (mm/mm).
            horizontal_worst_case:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: max over δq ∈ [−1, 1]⁶ mm of |(J_x_q·δq)_xy| (mm/mm).
            vertical_worst_case:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: Σ_i |∂p_z/∂q_i| (mm/mm).
            nonlinearity_index:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: max_i |½·∂²p/∂q_i²| / |∂p/∂q_i| (per mm of joint step).
            curvature_per_mm:
              $ref: '#/components/schemas/ConditioningMapColumn'
              description: Curvature (1/mm) of the platform path of a joint-space line starting along x, y or z, the largest.
        statistics:
          type: object
          required: [condition_number, inverse_condition_number, manipulability, horizontal_amplification,
                     vertical_amplification, horizontal_worst_case, vertical_worst_case, nonlinearity_index,
                     curvature_per_mm]
          additionalProperties:
            $ref: '#/components/schemas/FieldRange'
        failures:
          type: array
          description: The unreachable points.
          items:
            type: object
            required: [index, reason, ik]
            properties:
              index:
                type: integer
                minimum: 0
              reason:
                type: string
              ik:
                $ref: '#/components/schemas/IkFailure'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    # ---- optimizations ----
    DesignVariableName:
      description: |
        A design variable (units as the name). symmetric (7): base_radius_mm,
        base_half_angle_deg, base_height_mm (fixed by default), platform_radius_mm,
        platform_half_angle_deg, bar_length_mm (all six bars), home_elevation_mm. free (43):
        leg<i>.base_anchor_<x|y|z>_mm, leg<i>.platform_joint_<x|y|z>_mm, leg<i>.bar_length_mm
        (i = 0..5) and home_elevation_mm.
      type: string
      pattern: '^(base_radius_mm|base_half_angle_deg|base_height_mm|platform_radius_mm|platform_half_angle_deg|bar_length_mm|home_elevation_mm|leg[0-5]\.(base_anchor|platform_joint)_[xyz]_mm|leg[0-5]\.bar_length_mm)$'
    DesignVariableSpec:
      description: |
        Overrides of one variable's defaults: `free` (false holds it at its start value), and
        its bounds as `min` and/or `max` (the other bound keeps its default) or as `max_change`
        (bounds start ± max_change), not both (422 at /max_change). Default bounds (symmetric):
        radii and bar length 0.25..2 × start, base half-angle 0..60°, platform half-angle
        −60..60°, elevation start ± the start bar length; (free): coordinates start ± 50 mm,
        bar lengths 0.25..2 × start. A free variable needs min < max (422 at the variable), and
        at least one variable must be free (422 at /design_space/variables).
      type: object
      additionalProperties: false
      properties:
        free:
          type: boolean
        min:
          type: number
        max:
          type: number
        max_change:
          type: number
          exclusiveMinimum: 0
    DesignSpaceRequest:
      description: |
        Which geometric quantities the search may change. `symmetric` needs a start geometry that
        is three-fold symmetric in the prototype's leg order within 0.01 mm (422 at
        /design_space/parameterization otherwise; use `free`).
      type: object
      additionalProperties: false
      properties:
        parameterization:
          $ref: '#/components/schemas/Parameterization'
        variables:
          description: |
            Per-variable overrides, keyed by variable name (an unknown name for the
            parameterization is 422 at /design_space/variables/<name>). With `free`, a name
            without its `leg<i>.` prefix (`base_anchor_z_mm`, `bar_length_mm`, ...) sets that
            variable of all six legs; a per-leg name given as well overrides it.
          type: object
          propertyNames:
            pattern: '^(base_radius_mm|base_half_angle_deg|base_height_mm|platform_radius_mm|platform_half_angle_deg|bar_length_mm|home_elevation_mm|(leg[0-5]\.)?(base_anchor|platform_joint)_[xyz]_mm|leg[0-5]\.bar_length_mm)$'
          additionalProperties:
            $ref: '#/components/schemas/DesignVariableSpec'
    Parameterization:
      description: 'symmetric: seven variables of a three-fold symmetric layout; free: every anchor, joint and bar length and the elevation (43 variables).'
      type: string
      enum: [symmetric, free]
      default: symmetric
    ObjectiveKind:
      description: |
        first_order: per pose, the first-order worst case over the tolerance set;
        monte_carlo: per pose and sample, the deviation of a fixed set of sampled geometries
        (common random numbers, so the objective is deterministic).
      type: string
      enum: [first_order, monte_carlo]
      default: first_order
    ObjectiveOptions:
      description: |
        The objective is the maximum over the workspace poses (and samples) of
        horizontal_weight·|(dx, dy)| + vertical_weight·|dz| + yaw_weight_mm_per_deg·|rz| (mm).
        At least one weight must be positive (422 at /objective). `samples_per_pose` and `seed`
        are used by the monte_carlo kind only (poses × samples_per_pose ≤ 100000, 422 at
        /objective/samples_per_pose); the first_order kind accepts and ignores them.
      type: object
      additionalProperties: false
      properties:
        kind:
          $ref: '#/components/schemas/ObjectiveKind'
        horizontal_weight:
          type: number
          minimum: 0
          default: 1
        vertical_weight:
          type: number
          minimum: 0
          default: 0
        yaw_weight_mm_per_deg:
          type: number
          minimum: 0
          default: 0
          description: mm of objective per degree of yaw deviation.
        samples_per_pose:
          type: integer
          minimum: 1
          maximum: 1000
          default: 16
        seed:
          $ref: '#/components/schemas/Seed'
    ObjectiveEcho:
      description: The objective as used (defaults filled in); `kind` says which.
      oneOf:
        - $ref: '#/components/schemas/FirstOrderObjectiveEcho'
        - $ref: '#/components/schemas/MonteCarloObjectiveEcho'
      discriminator:
        propertyName: kind
        mapping:
          first_order: '#/components/schemas/FirstOrderObjectiveEcho'
          monte_carlo: '#/components/schemas/MonteCarloObjectiveEcho'
    FirstOrderObjectiveEcho:
      type: object
      additionalProperties: false
      required: [kind, horizontal_weight, vertical_weight, yaw_weight_mm_per_deg]
      properties:
        kind:
          const: first_order
        horizontal_weight:
          type: number
          minimum: 0
        vertical_weight:
          type: number
          minimum: 0
        yaw_weight_mm_per_deg:
          type: number
          minimum: 0
    MonteCarloObjectiveEcho:
      type: object
      additionalProperties: false
      required: [kind, horizontal_weight, vertical_weight, yaw_weight_mm_per_deg, samples_per_pose, seed]
      properties:
        kind:
          const: monte_carlo
        horizontal_weight:
          type: number
          minimum: 0
        vertical_weight:
          type: number
          minimum: 0
        yaw_weight_mm_per_deg:
          type: number
          minimum: 0
        samples_per_pose:
          type: integer
          minimum: 1
          maximum: 1000
        seed:
          $ref: '#/components/schemas/Seed'
    ConstraintName:
      type: string
      enum: [reach, stroke, ball_joint, bar_clearance, condition_number, vertical_deviation, footprint, platform_size,
             actuator_spacing, platform_joint_spacing]
    ConstraintLimitName:
      description: The limit's field name, by constraint in the order of ConstraintName.
      type: string
      enum: [min_bar_angle_deg, margin_mm, max_angle_deg, bar_diameter_mm, max, max_mm, max_radius_mm, min_radius_mm,
             min_mm]
    DesignConstraintsRequest:
      description: |
        Per constraint, `enabled` (default true) and its limit (default in brackets). Values are
        worst cases over the workspace poses (the home pose added for reach and stroke), legs and
        pairs. Every limit, even of a disabled constraint, must be finite; the upper limits must
        be positive and the others (but reach and stroke) not negative (422 at
        /constraints/<name>/<limit>). An unknown constraint or limit name is 422.
      type: object
      additionalProperties: false
      properties:
        reach:
          description: 'Min bar angle to the plane ⊥ its axis ≥ min_bar_angle_deg [10]; 0° is the reach limit.'
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            min_bar_angle_deg: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90, default: 10}
        stroke:
          description: Min distance of each joint travel to either stroke end ≥ margin_mm [0].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            margin_mm: {type: number, default: 0}
        ball_joint:
          description: Max swivel of a bar at either ball joint from its home direction ≤ max_angle_deg [25].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            max_angle_deg: {type: number, exclusiveMinimum: 0, default: 25}
        bar_clearance:
          description: Min distance between two bars' centre lines ≥ bar_diameter_mm [10].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            bar_diameter_mm: {type: number, minimum: 0, default: 10}
        condition_number:
          description: Max condition number ≤ max [2 × the start geometry's, at least 10; 100 if the start does not reach the workspace].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            max: {type: number, exclusiveMinimum: 0}
        vertical_deviation:
          description: Max first-order worst-case |dz| ≤ max_mm [the start geometry's; 1 mm if the start does not reach the workspace].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            max_mm: {type: number, exclusiveMinimum: 0}
        footprint:
          description: Max horizontal distance of a base anchor from the base z axis ≤ max_radius_mm [the start geometry's largest].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            max_radius_mm: {type: number, exclusiveMinimum: 0}
        platform_size:
          description: Min horizontal distance of a platform joint from the platform z axis ≥ min_radius_mm [40].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            min_radius_mm: {type: number, minimum: 0, default: 40}
        actuator_spacing:
          description: Min distance between two actuator axes (over the strokes) ≥ min_mm [60].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            min_mm: {type: number, minimum: 0, default: 60}
        platform_joint_spacing:
          description: Min distance between two platform joints ≥ min_mm [20].
          type: object
          additionalProperties: false
          properties:
            enabled: {type: boolean, default: true}
            min_mm: {type: number, minimum: 0, default: 20}
    SearchOptions:
      description: |
        The multi-start local search: one start from the start geometry, the others from the best
        of 24 random points in the bounds (drawn from `seed`). `max_evaluations` counts candidate
        evaluations (finite differences included) and is shared by the starts; the Pareto sweep
        has its own budget. `time_limit_s` is a wall-clock safety net for the search and the sweep.
      type: object
      additionalProperties: false
      properties:
        method:
          description: 'slsqp: NLopt LD_SLSQP with central-difference gradients; cobyla: NLopt LN_COBYLA, derivative-free.'
          type: string
          enum: [slsqp, cobyla]
          default: slsqp
        starts:
          type: integer
          minimum: 1
          maximum: 1000
          default: 8
        seed:
          $ref: '#/components/schemas/Seed'
        max_evaluations:
          type: integer
          minimum: 1
          maximum: 100000000
          default: 20000
        time_limit_s:
          type: number
          exclusiveMinimum: 0
          maximum: 86400
          default: 120
        relative_tolerance:
          description: ftol_rel and xtol_rel of each local search.
          type: number
          exclusiveMinimum: 0
          exclusiveMaximum: 1
          default: 0.000001
        threads:
          $ref: '#/components/schemas/Threads'
    OptimizationRequest:
      type: object
      additionalProperties: false
      description: |
        Exactly one of `preset` and `geometry` (the start geometry); every other field is
        optional. The defaults are the paper-prototype set-up: the symmetric design space, the
        paper's combined tolerances (bar_length_mm 0.2, axis_position_mm 0.1,
        axis_orientation_arcmin 20), the x, y −30..30 mm grid in 5 mm steps about home (169
        poses), the first-order horizontal objective, the default constraints and a footprint
        sweep at 1, 1.25, 1.5 and 2 × the footprint limit.
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        design_space:
          $ref: '#/components/schemas/DesignSpaceRequest'
        tolerances:
          $ref: '#/components/schemas/Tolerances'
          description: As in a study (an absent field is 0); without the object, the paper's combined tolerances.
        workspace:
          description: |
            As in a study, but every position is an OFFSET (mm, base frame) from the home
            position, whose z is a design variable; rotations are absolute. At most 10000 poses
            (422 at /workspace).
          allOf:
            - $ref: '#/components/schemas/Workspace'
            - type: object
              properties:
                poses:
                  maxItems: 10000
        objective:
          $ref: '#/components/schemas/ObjectiveOptions'
        constraints:
          $ref: '#/components/schemas/DesignConstraintsRequest'
        search:
          $ref: '#/components/schemas/SearchOptions'
        study:
          description: |
            The Monte Carlo studies in the result (of the start, the optimum and each Pareto
            point); poses × samples_per_pose ≤ 2000000 (422 at /study/samples_per_pose).
          type: object
          additionalProperties: false
          properties:
            samples_per_pose:
              type: integer
              minimum: 1
              maximum: 100000
              default: 100
            seed:
              $ref: '#/components/schemas/Seed'
        pareto:
          description: |
            The trade-off sweep, run only when an optimum was found: the search repeated (one
            local search from the previous point) with the footprint limit set to each radius,
            ascending.
          type: object
          additionalProperties: false
          properties:
            footprint_radii_mm:
              description: Default 1, 1.25, 1.5 and 2 × the footprint limit; [] for no sweep.
              type: array
              maxItems: 20
              items:
                type: number
                exclusiveMinimum: 0
            max_evaluations_per_point:
              type: integer
              minimum: 1
              maximum: 100000000
              default: 2000
    ConstraintEvaluation:
      description: |
        One constraint at one design. `value` is the design's worst case in the limit's unit
        (null when it cannot be computed, e.g. an unreachable pose or a singular Jacobian: see
        `where`), `violation` how far it is beyond the limit (negative: the margin; null when not
        computable). satisfied: violation ≤ 1e-6 × max(|limit|, unit); active: satisfied and
        within 1e-3 × that of the limit.
      type: object
      required: [name, enabled, limit_name, limit, value, violation, satisfied, active, where]
      properties:
        name:
          $ref: '#/components/schemas/ConstraintName'
        enabled:
          type: boolean
        limit_name:
          $ref: '#/components/schemas/ConstraintLimitName'
        limit:
          type: number
        value:
          type: [number, 'null']
        violation:
          type: [number, 'null']
        satisfied:
          type: boolean
        active:
          type: boolean
        where:
          type: string
          description: Where the worst case is, e.g. "pose 12, leg 3", "bars 0 and 5 at pose 0", "axes 0 and 5", or why it is undefined.
          examples: ['pose 0, leg 1, base joint']
    OptimizationDesign:
      description: |
        One design judged (the start, or the optimum): its geometry and variable values, the
        criteria over the workspace and, when every pose is reachable, its Monte Carlo study.
      type: object
      required: [geometry, values, computable, feasible, objective_mm, worst_violation, first_order, constraints,
                 active_constraints, monte_carlo]
      properties:
        geometry:
          $ref: '#/components/schemas/Geometry'
          description: Loadable as a request's geometry.
        values:
          description: Every design variable's value, by name (units as the names).
          type: object
          propertyNames:
            $ref: '#/components/schemas/DesignVariableName'
          additionalProperties:
            type: number
        computable:
          type: boolean
          description: Every pose reachable and every Jacobian regular (and, monte_carlo, every sample's FK converged).
        feasible:
          type: boolean
          description: Computable and worst_violation ≤ 1e-6.
        objective_mm:
          type: [number, 'null']
          minimum: 0
          description: The objective (mm); null when not computable.
        worst_violation:
          type: [number, 'null']
          description: Max over the enabled constraints of the normalized violation (≤ 1e-6 feasible; negative, the smallest margin); null when one cannot be computed.
        first_order:
          description: First-order worst cases, max over the poses (whatever the objective kind).
          type: object
          required: [max_horizontal_mm, max_vertical_mm, max_yaw_deg]
          properties:
            max_horizontal_mm: {type: number, minimum: 0}
            max_vertical_mm: {type: number, minimum: 0}
            max_yaw_deg: {type: number, minimum: 0}
        constraints:
          description: All ten constraints, in the order of ConstraintName.
          type: array
          minItems: 10
          maxItems: 10
          items:
            $ref: '#/components/schemas/ConstraintEvaluation'
        active_constraints:
          description: The enabled constraints that are active (at their limit).
          type: array
          items:
            $ref: '#/components/schemas/ConstraintName'
        monte_carlo:
          description: |
            The Monte Carlo study of the request's tolerances (`study` settings) over the
            workspace about this design's home (absolute poses), with its first-order bounds;
            null when the design is not computable or a pose needs a travel beyond a stroke (the
            stroke constraint says where).
          oneOf:
            - type: 'null'
            - type: object
              required: [max_horizontal_mm, study]
              properties:
                max_horizontal_mm:
                  type: number
                  minimum: 0
                  description: Max over the poses of the worst sample's |(dx, dy)| (mm).
                study:
                  $ref: '#/components/schemas/StudyResult'
    OptimizationStatistics:
      description: A component's statistics over the poses of a study; null when that side was not studied.
      oneOf:
        - $ref: '#/components/schemas/Statistics'
        - type: 'null'
    OptimizationStart:
      description: One local search of the multi-start.
      type: object
      required: [origin, initial_values, nlopt_result, evaluations, returned_objective_mm, returned_worst_violation,
                 returned_feasible, best_feasible_objective_mm]
      properties:
        origin:
          description: |
            start_geometry (the first), random; when no start found a feasible point,
            feasibility_search (the largest violation minimized from the least infeasible
            candidate) and, if that succeeded, after_feasibility_search.
          type: string
          enum: [start_geometry, random, feasibility_search, after_feasibility_search]
        initial_values:
          description: Every design variable's value where the search began.
          type: object
          propertyNames:
            $ref: '#/components/schemas/DesignVariableName'
          additionalProperties:
            type: number
        nlopt_result:
          description: Why the local search stopped.
          type: string
          enum: [success, stopval_reached, ftol_reached, xtol_reached, maxeval_reached, maxtime_reached, failure,
                 invalid_args, out_of_memory, roundoff_limited, forced_stop, unknown]
        evaluations:
          type: integer
          minimum: 0
        returned_objective_mm:
          type: [number, 'null']
          description: At the point NLopt returned, evaluated again; null when not computable.
        returned_worst_violation:
          type: [number, 'null']
        returned_feasible:
          type: boolean
        best_feasible_objective_mm:
          type: [number, 'null']
          description: The best feasible point this start visited; null if none.
    OptimizationHistoryPoint:
      description: One search iterate (thinned by 2 whenever the history passes 4096 points).
      type: object
      required: [evaluations, start, objective_mm, worst_violation, best_feasible_objective_mm]
      properties:
        evaluations:
          type: integer
          minimum: 0
          description: Candidate evaluations so far.
        start:
          type: integer
          minimum: 0
          description: Index into `starts`.
        objective_mm:
          type: [number, 'null']
          description: At this iterate; null when not computable.
        worst_violation:
          type: [number, 'null']
        best_feasible_objective_mm:
          type: [number, 'null']
          description: So far; null before the first feasible point.
    ParetoPoint:
      description: |
        The search with the footprint limit set to `footprint_radius_mm`: from the main optimum,
        the limit moved to the radius in steps of at most a quarter of the request's limit, one
        local search per step. Each point depends only on the request and the main optimum (the
        service runs them as parallel shards). A point whose own search found nothing as good as
        a smaller radius's design holds that design instead (a larger footprint admits it), named
        by `design_from_footprint_radius_mm`. Where no feasible design was found, `objective_mm`,
        `base_radius_mm`, `monte_carlo_max_horizontal_mm` and `geometry` are null and
        `active_constraints` is empty; `monte_carlo_max_horizontal_mm` is also null for a feasible
        design that could not be studied.
      type: object
      required: [footprint_radius_mm, feasible, objective_mm, monte_carlo_max_horizontal_mm, base_radius_mm,
                 active_constraints, evaluations, design_from_footprint_radius_mm, geometry]
      properties:
        footprint_radius_mm:
          type: number
          exclusiveMinimum: 0
        feasible:
          type: boolean
        objective_mm:
          type: [number, 'null']
          minimum: 0
        monte_carlo_max_horizontal_mm:
          type: [number, 'null']
          minimum: 0
        base_radius_mm:
          type: [number, 'null']
          minimum: 0
          description: The largest base anchor radius the design uses.
        active_constraints:
          type: array
          items:
            $ref: '#/components/schemas/ConstraintName'
        evaluations:
          type: integer
          minimum: 0
          description: Candidate evaluations of this point's search (0 for the radius equal to the footprint limit, which reuses the optimum).
        design_from_footprint_radius_mm:
          type: [number, 'null']
          exclusiveMinimum: 0
          description: Null, or the smaller radius whose design this point holds because its own search found no better one.
        geometry:
          oneOf:
            - $ref: '#/components/schemas/Geometry'
            - type: 'null'
    OptimizationResult:
      description: |
        A geometry optimization as delivered in a job's `result` (a cancelled job has none).
        status optimized: `optimum` is the best feasible design found, `worst_violation` its
        worst (≤ 1e-6) and `worst_constraint` "". status infeasible: `optimum` is null,
        `message` lists what the least infeasible candidate violates, `worst_violation` and
        `worst_constraint` are its worst (null and "" when no candidate could be evaluated).
        Non-finite numbers are null.
      type: object
      required: [library_version, status, stop_reason, message, evaluations, wall_s, worst_violation, worst_constraint,
                 parameterization, method, seed, objective, tolerances, variables, start, optimum, comparison, starts,
                 history, pareto]
      properties:
        library_version:
          type: string
        status:
          type: string
          enum: [optimized, infeasible, cancelled]
          description: cancelled only where the search was stopped by its caller (a cancelled job has no result).
        stop_reason:
          type: string
          enum: [completed, evaluation_budget, time_limit, cancelled]
          description: |
            completed: every start ran to its own stopping test; evaluation_budget: at least one
            local search was cut short by its share of the budget; time_limit: search.time_limit_s
            stopped it.
        message:
          type: string
          examples: ['best feasible design: objective 2.139 mm (start 4.011 mm) after 298 search evaluations']
        evaluations:
          type: integer
          minimum: 0
          description: Candidate evaluations in all (the Pareto sweep's included).
        wall_s:
          type: number
          minimum: 0
          description: Wall-clock time of the search (not reproducible).
        worst_violation:
          type: [number, 'null']
        worst_constraint:
          description: The constraint of worst_violation when infeasible; "" otherwise.
          anyOf:
            - $ref: '#/components/schemas/ConstraintName'
            - const: ''
        parameterization:
          $ref: '#/components/schemas/Parameterization'
        method:
          type: string
          enum: [slsqp, cobyla]
        seed:
          $ref: '#/components/schemas/Seed'
          description: search.seed.
        objective:
          $ref: '#/components/schemas/ObjectiveEcho'
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        variables:
          description: Every variable of the parameterization, in order, with its bounds as used.
          type: array
          items:
            type: object
            required: [name, free, min, max, start, optimum]
            properties:
              name:
                $ref: '#/components/schemas/DesignVariableName'
              free:
                type: boolean
              min:
                type: number
              max:
                type: number
              start:
                type: number
              optimum:
                type: [number, 'null']
                description: Null without an optimum.
        start:
          $ref: '#/components/schemas/OptimizationDesign'
          description: The start geometry as given.
        optimum:
          description: The best feasible design; null without one.
          oneOf:
            - $ref: '#/components/schemas/OptimizationDesign'
            - type: 'null'
        comparison:
          description: Start against optimum; null fields where a side has no value or was not studied.
          type: object
          required: [objective_mm, monte_carlo_max_horizontal_mm, table]
          properties:
            objective_mm:
              type: object
              required: [start, optimum]
              properties:
                start: {type: [number, 'null'], minimum: 0}
                optimum: {type: [number, 'null'], minimum: 0}
            monte_carlo_max_horizontal_mm:
              type: object
              required: [start, optimum, improvement]
              properties:
                start: {type: [number, 'null'], minimum: 0}
                optimum: {type: [number, 'null'], minimum: 0}
                improvement:
                  type: [number, 'null']
                  minimum: 0
                  description: start ÷ optimum.
            table:
              description: Per pose component, the statistics over the poses of max |deviation| of both studies (mm, deg).
              type: array
              minItems: 6
              maxItems: 6
              items:
                type: object
                required: [component, start, optimum]
                properties:
                  component:
                    type: string
                    enum: [dx_mm, dy_mm, dz_mm, rx_deg, ry_deg, rz_deg]
                  start:
                    $ref: '#/components/schemas/OptimizationStatistics'
                  optimum:
                    $ref: '#/components/schemas/OptimizationStatistics'
        starts:
          type: array
          items:
            $ref: '#/components/schemas/OptimizationStart'
        history:
          type: array
          items:
            $ref: '#/components/schemas/OptimizationHistoryPoint'
        pareto:
          description: One point per requested radius, ascending; empty without an optimum or for `footprint_radii_mm` [].
          type: array
          maxItems: 20
          items:
            $ref: '#/components/schemas/ParetoPoint'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    OptimizationBestSoFar:
      description: An optimization's best so far.
      type: object
      required: [evaluations, best_objective_mm, feasible]
      properties:
        evaluations:
          type: integer
          minimum: 0
          description: Candidate evaluations so far.
        best_objective_mm:
          type: [number, 'null']
          minimum: 0
          description: The best feasible point's objective, or while none is feasible the least infeasible one's (mm); null if not computable.
        feasible:
          type: boolean
          description: Whether a feasible point has been found.
    # ---- diagnoses ----
    DiagnosisRequest:
      type: object
      additionalProperties: false
      description: |
        Exactly one of `preset` and `geometry` (the nominal geometry the recording is compared
        with), and the recording.
      oneOf:
        - required: [preset]
        - required: [geometry]
      required: [recording_csv]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        recording_csv:
          type: string
          description: |
            The recording as CSV text, one row per measured stop in the order the machine
            executed them. Header columns (order free, names case-sensitive): `q1_mm` … `q6_mm`
            (required; commanded joint travel from home, mm, legs 1 to 6), `x_mm`, `y_mm`, `z_mm`
            (required; the measured platform origin in B, absolute), `rx_deg`, `ry_deg`, `rz_deg`
            (optional; R = Rz(rz)·Ry(ry)·Rx(rx)), `t_s` (optional; seconds since the start, never
            decreasing) and any other numeric column as a named covariate (`temp_C` and `load_N`
            are read by thermal_growth and compliance). Lines starting with '#' before the header
            are comments; blank lines are skipped. An empty pose cell means "not measured" for
            that stop; every other cell must be a finite decimal number. At least 60 data rows
            (the model's geometric parameters). Any error (no header, empty or duplicate column
            name, missing required column, too few or too many cells, empty required cell,
            non-numeric cell, NaN or infinity, t_s decreasing, too few rows) is 422 at
            `/recording_csv` with a reason that starts "line <N>, column <name>: ".
        heldout_fraction:
          type: number
          minimum: 0.1
          maximum: 0.5
          default: 0.3
          description: The share of the stops, the last ones in execution order, held out from every fit and used to judge the effects.
        screw_lead_mm:
          type: number
          exclusiveMinimum: 0
          default: 10
          description: The declared screw lead (mm per turn); lead_periodic also scans the periods the residual repeats with and reports the fitted lead.
        measurement_noise_mm:
          type: number
          minimum: 0
          default: 0
          description: The instrument's declared noise, 1σ per position coordinate (mm); 0 or absent estimates the noise floor from the recording (repeated stops, else neighbour differences).
    DiagnosisComponents:
      description: One value per pose component (mm, deg); null where not finite (e.g. a component never measured).
      type: object
      required: [x_mm, y_mm, z_mm, rx_deg, ry_deg, rz_deg]
      properties:
        x_mm: {type: [number, 'null']}
        y_mm: {type: [number, 'null']}
        z_mm: {type: [number, 'null']}
        rx_deg: {type: [number, 'null']}
        ry_deg: {type: [number, 'null']}
        rz_deg: {type: [number, 'null']}
    DiagnosisAnalysis:
      description: |
        The residuals (measured − predicted) of one model over every stop: `baseline` the nominal
        geometry, `geometry` the geometric calibration alone, `final` the geometry with the kept
        effects (both fitted on every stop). Non-finite numbers are null.
      type: object
      required: [rms_mm, max_mm, stops, components, legs, correlations, map]
      properties:
        rms_mm:
          type: [number, 'null']
          minimum: 0
          description: RMS per coordinate over every measured x, y, z (mm).
        max_mm:
          type: [number, 'null']
          minimum: 0
          description: The largest |Δp| of a stop whose position was measured (mm).
        stops:
          type: integer
          minimum: 0
          description: Stops whose prediction (FK of the commanded joints) converged.
        components:
          type: object
          required: [rms, max_abs]
          properties:
            rms:
              $ref: '#/components/schemas/DiagnosisComponents'
            max_abs:
              $ref: '#/components/schemas/DiagnosisComponents'
        legs:
          description: The residual mapped to the joints through J_q_x (the joint error that would explain it), per leg.
          type: array
          minItems: 6
          maxItems: 6
          items:
            type: object
            required: [leg, rms_mm, max_abs_mm]
            properties:
              leg:
                type: integer
                minimum: 1
                maximum: 6
              rms_mm:
                type: [number, 'null']
                minimum: 0
              max_abs_mm:
                type: [number, 'null']
                minimum: 0
        correlations:
          description: |
            Every candidate signal against every leg's joint residual: Pearson r (0 if fewer than
            3 stops or a constant series); for screw_phase the magnitude of the correlations with
            the sine and cosine of the screw phase (≥ 0).
          type: array
          items:
            type: object
            required: [leg, signal, r]
            properties:
              leg:
                type: integer
                minimum: 1
                maximum: 6
              signal:
                type: string
                description: '"t_s", "q1_mm" … "q6_mm", "direction_of_travel", "travel_since_reversal_mm", "screw_phase", "leg_force_N", or a covariate''s column name.'
              r:
                type: [number, 'null']
        map:
          description: The measured x, y range cut into nx × ny cells (x fastest).
          type: object
          required: [nx, ny, x_range_mm, y_range_mm, cells]
          properties:
            nx:
              type: integer
              minimum: 0
            ny:
              type: integer
              minimum: 0
            x_range_mm:
              type: array
              prefixItems:
                - {type: number, title: x_min_mm}
                - {type: number, title: x_max_mm}
              minItems: 2
              maxItems: 2
            y_range_mm:
              type: array
              prefixItems:
                - {type: number, title: y_min_mm}
                - {type: number, title: y_max_mm}
              minItems: 2
              maxItems: 2
            cells:
              type: array
              items:
                type: object
                required: [x_mm, y_mm, stops, rms_mm]
                properties:
                  x_mm:
                    type: number
                    description: The cell's centre in B.
                  y_mm:
                    type: number
                  stops:
                    type: integer
                    minimum: 0
                  rms_mm:
                    type: [number, 'null']
                    minimum: 0
                    description: RMS per coordinate of the cell's stops (0 if none).
        structure:
          $ref: '#/components/schemas/DiagnosisStructure'
        per_stop:
          description: Per stop, in recording order (the service always sends it).
          type: object
          required: [position_residual_mm, joint_residual_mm]
          properties:
            position_residual_mm:
              description: '[dx, dy, dz] (0 where not measured); null where the prediction did not converge.'
              type: array
              items:
                oneOf:
                  - type: 'null'
                  - type: array
                    minItems: 3
                    maxItems: 3
                    items:
                      type: [number, 'null']
            joint_residual_mm:
              description: The six legs' joint residuals; null unless the whole pose was measured and the prediction converged.
              type: array
              items:
                oneOf:
                  - type: 'null'
                  - type: array
                    minItems: 6
                    maxItems: 6
                    items:
                      type: [number, 'null']
    DiagnosisStructureTest:
      type: object
      required: [series, signal, family, score, effect_size, leg]
      properties:
        series:
          type: string
          description: '"leg N" (its equivalent joint residual), "x", "y", "z" (the position residual) or "rx", "ry", "rz" (the rotation residual).'
        leg:
          type: [integer, 'null']
          minimum: 1
          maximum: 6
        signal:
          type: string
          description: e.g. t_s, t_period_900s, q2_mm, direction_of_travel, direction_by_travel, pose_move_sign_rz, screw_phase_5.01mm, temp_C, lag1_autocorrelation.
        family:
          $ref: '#/components/schemas/DiagnosisSignalFamily'
        score:
          type: [number, 'null']
          description: −log10 p of "the residual does not depend on the signal".
        effect_size:
          type: [number, 'null']
          description: η of the binned analysis of variance, |r| of the lag-1 autocorrelation, or the sine fit's correlation.
        r:
          type: [number, 'null']
          description: In verdict.signals, the effect size again.
        period_mm:
          type: [number, 'null']
        period_s:
          type: [number, 'null']
          description: A harmonic of time (family time), its period.
        scanned:
          type: integer
          minimum: 2
          description: Frequencies a periodogram scanned to find this peak; tests are ranked by score − log10(scanned).
    DiagnosisSignalFamily:
      type: string
      enum: [time, joint, direction, reversal_travel, screw_phase, temperature, load, pose, order, velocity, covariate]
    DiagnosisStructure:
      description: What remains after a stage, tested against every signal; the significant tests (else the three strongest).
      type: object
      required: [structure_found, test_count, threshold_score, tests]
      properties:
        structure_found:
          type: boolean
        test_count:
          type: integer
          minimum: 0
        threshold_score:
          type: [number, 'null']
          description: −log10(0.01 / test_count) (Bonferroni).
        tests:
          type: array
          items:
            $ref: '#/components/schemas/DiagnosisStructureTest'
    DiagnosisNoiseFloor:
      type: object
      required: [position_mm, method, estimates, repeated_groups, repeated_dof, difference_stops, difference_may_be_inflated, text]
      properties:
        position_mm:
          type: [number, 'null']
          minimum: 0
          description: The floor, 1σ per position coordinate.
        method:
          type: string
          enum: [declared, repeated_stops, difference]
        estimates:
          type: object
          required: [declared, repeated_stops, difference, difference_final]
          properties:
            declared: {type: [number, 'null']}
            repeated_stops: {type: [number, 'null']}
            difference: {type: [number, 'null']}
            difference_final:
              type: [number, 'null']
              description: The neighbour-difference estimate on the final model's residuals.
        repeated_groups: {type: integer, minimum: 0}
        repeated_dof: {type: integer, minimum: 0}
        difference_stops: {type: integer, minimum: 0}
        difference_pairing:
          type: string
          description: 'The pairing of neighbouring stops whose differences gave the difference estimate (the smallest well-determined one): "time", "leg<i>_travel", "leg_directions", "pose_move_signs", "pose_<x|y|z|rx|ry|rz>", "covariate_<name>", "joint_and_time", "all_signals" or "last_move"; empty if none could be formed.'
        difference_standard_error_mm:
          type: [number, 'null']
          minimum: 0
          description: 1σ uncertainty of the difference estimate.
        difference_bias_bound_mm:
          type: [number, 'null']
          minimum: 0
          description: How much structure the all-signal pairing's remaining disagreement on the signals may have added to its estimate (null without that pairing).
        difference_may_be_inflated:
          type: boolean
          description: True when the floor is the difference estimate and its pairing's neighbours lie unusually far apart on the signals (the spacing's z above the threshold), so structure may have inflated it; the verdict is then never "explained" (the text says why).
        difference_pairings:
          type: array
          description: Every pairing's estimate on the geometry-only residual.
          items:
            type: object
            required: [pairing, mm, standard_error_mm, pseudo_residuals]
            properties:
              pairing: {type: string}
              mm: {type: [number, 'null'], minimum: 0}
              standard_error_mm: {type: [number, 'null'], minimum: 0}
              pseudo_residuals: {type: integer, minimum: 0}
              bias_bound_mm:
                type: [number, 'null']
                minimum: 0
                description: The all-signal pairing's bias bound; null for the other pairings.
        text:
          type: string
        rotation_deg:
          type: [number, 'null']
          minimum: 0
          description: Where rotations were measured, the rotation floor, 1σ per rotation component (deg).
        rotation_method:
          type: string
          enum: [repeated_stops, difference, '']
        rotation_estimates:
          type: object
          properties:
            repeated_stops: {type: [number, 'null']}
            difference: {type: [number, 'null']}
            difference_final: {type: [number, 'null']}
        rotation_difference_pairing:
          type: string
          description: The pairing that gave the rotation's difference estimate.
        rotation_difference_standard_error_deg:
          type: [number, 'null']
          minimum: 0
    DiagnosisVerdict:
      type: object
      required: [state, text, heldout_to_floor, excess_rms_mm, legs, signals, location]
      properties:
        state:
          type: string
          enum: [explained, unexplained]
          description: explained only when the final held-out RMS is within 1.25 × the noise floor and no signal predicts the final residual.
        text:
          type: string
          description: The sentence; it says the model "explains the recording" only when state is explained.
        heldout_to_floor:
          type: [number, 'null']
        excess_rms_mm:
          type: [number, 'null']
          minimum: 0
        rotation_heldout_to_floor:
          type: [number, 'null']
          description: Where rotations were measured, the final held-out rotation RMS over the rotation floor (unexplained above 1.25).
        excess_rms_deg:
          type: [number, 'null']
          minimum: 0
        legs:
          $ref: '#/components/schemas/DiagnosisLegList'
        signals:
          type: array
          items:
            $ref: '#/components/schemas/DiagnosisStructureTest'
        location:
          type: string
    DiagnosisLegList:
      description: Legs, 1-based.
      type: array
      items:
        type: integer
        minimum: 1
        maximum: 6
    DiagnosisGeometricParameter:
      description: A geometric parameter's name (the leg is given apart); the axis tilts are in rad.
      type: string
      enum: [bar_length_mm, base_anchor_x_mm, base_anchor_y_mm, base_anchor_z_mm, axis_tilt_1_rad, axis_tilt_2_rad,
             platform_joint_x_mm, platform_joint_y_mm, platform_joint_z_mm, joint_zero_offset_mm]
    DiagnosisIdentifiability:
      description: Of the 60 geometric parameters over the training stops.
      type: object
      required: [parameter_count, identifiable_count, condition_number, observability_index, singular_values,
                 unidentifiable, note]
      properties:
        parameter_count:
          type: integer
          minimum: 0
        identifiable_count:
          type: integer
          minimum: 0
        condition_number:
          type: [number, 'null']
          description: σ_max / σ_min over the identifiable directions.
        observability_index:
          type: [number, 'null']
          description: (σ_1···σ_r)^(1/r) / sqrt(residual count) (Borm and Menq's O1).
        singular_values:
          description: Of the weighted Jacobian with each parameter scaled by its tolerance, descending.
          type: array
          items:
            type: [number, 'null']
        unidentifiable:
          description: Combinations of parameters that move no measurement (to first order); not fitted.
          type: array
          items:
            type: object
            required: [combination, coefficients]
            properties:
              combination:
                type: string
                description: 'e.g. "leg 1: base_anchor_z_mm - joint_zero_offset_mm".'
              coefficients:
                type: array
                items:
                  type: object
                  required: [leg, parameter, coefficient]
                  properties:
                    leg:
                      type: integer
                      minimum: 1
                      maximum: 6
                    parameter:
                      $ref: '#/components/schemas/DiagnosisGeometricParameter'
                    coefficient:
                      type: number
        note:
          type: string
    DiagnosisCalibration:
      type: object
      required: [parameters, residual_sigma_mm, note]
      properties:
        parameters:
          description: The 60 deviations from the nominal geometry (mm, rad), fitted on every stop with the kept effects.
          type: array
          items:
            type: object
            required: [leg, parameter, value, uncertainty]
            properties:
              leg:
                type: integer
                minimum: 1
                maximum: 6
              parameter:
                $ref: '#/components/schemas/DiagnosisGeometricParameter'
              value:
                type: [number, 'null']
              uncertainty:
                type: [number, 'null']
                description: 1σ within the identifiable directions.
        residual_sigma_mm:
          type: [number, 'null']
          minimum: 0
        note:
          type: string
    DiagnosisFinding:
      description: One kept effect, on all its legs.
      type: object
      required: [effect, legs, parameters, uncertainty, size_parameter, evidence, physics, signal, evidence_correlation,
                 heldout_rms_mm]
      properties:
        effect:
          type: string
          description: A library name (backlash, lead_scale, lead_periodic, thermal_growth, compliance) when kind is library, else a descriptive name that is never a library name.
        kind:
          type: string
          enum: [library, discovered]
        site:
          type: string
          enum: [leg, all_legs, geometry, platform, measurement]
        formula:
          type: string
        size:
          type: [number, 'null']
          description: The mean over the legs of the size parameter.
        size_unit:
          type: string
        constants:
          description: Fitted nonlinear constants (lead_mm, time_constant_s, ...), each with its 1σ.
          type: object
          additionalProperties:
            type: object
            required: [value, uncertainty]
            properties:
              value: {type: [number, 'null']}
              uncertainty: {type: [number, 'null']}
        signal_family:
          type: string
        runner_up:
          type: object
          required: [explanation, evidence]
          properties:
            explanation: {type: string}
            evidence: {type: string}
        site_distinguishable:
          type: boolean
          description: False when the held-out stops cannot tell this reading's site from the runner-up's (another
            site, neither predicting the held-out stops significantly better); the site is then not claimed.
        tied_site:
          type: [string, 'null']
          description: The runner-up's site when site_distinguishable is false, else null.
        plausible:
          type: boolean
        implausibility:
          type: string
        common_effect_note:
          type: string
        legs:
          $ref: '#/components/schemas/DiagnosisLegList'
        parameters:
          description: 'Per reported parameter (with its unit, the size first: dead_band_mm, scale_error_mm_per_mm, amplitude_mm and phase_deg, growth_mm_per_K or growth_mm_per_h, compliance_mm_per_N), one value per leg of `legs`.'
          type: object
          additionalProperties:
            type: array
            items:
              type: [number, 'null']
        uncertainty:
          description: As `parameters`, their 1σ.
          type: object
          additionalProperties:
            type: array
            items:
              type: [number, 'null']
        size_parameter:
          type: string
          description: The name of the parameter that gives the effect's size.
        evidence:
          type: string
        physics:
          type: string
          description: What the nominal model assumed and what is really happening.
        signal:
          type: string
          description: The signal the residual is plotted against (direction_of_travel, q_mm, q_mod_lead_mm, temp_C or t_s, leg_force_N).
        evidence_correlation:
          description: Per leg, r of the residual before the effect and its fitted correction.
          type: array
          items:
            type: [number, 'null']
        heldout_rms_mm:
          description: Held-out RMS per coordinate of the final model refitted without this effect, and of the final model.
          type: object
          required: [without, with]
          properties:
            without:
              type: [number, 'null']
            with:
              type: [number, 'null']
        series:
          description: Per leg, per stop (the service always sends it); residuals null where the whole pose was not measured.
          type: array
          items:
            type: object
            required: [leg, signal, residual_before_mm, residual_after_mm]
            properties:
              leg:
                type: [integer, 'null']
                minimum: 1
                maximum: 6
                description: null for a term at a pose site (then `component` says which position component).
              component:
                type: [string, 'null']
              signal:
                type: array
                items:
                  type: [number, 'null']
              residual_before_mm:
                type: array
                items:
                  type: [number, 'null']
              residual_after_mm:
                type: array
                items:
                  type: [number, 'null']
    DiagnosisSelectionStep:
      description: One round of the forward selection; the first rejected candidate ends it.
      type: object
      required: [effect, legs, screening_bic_change, bic_change, heldout_rms_before_mm, heldout_rms_after_mm, heldout_z,
                 accepted, reason]
      properties:
        effect:
          description: The best screened candidate ("" if none).
          type: string
        kind:
          type: string
          enum: [library, discovered]
        site:
          type: string
        candidate:
          type: string
        runner_up:
          type: string
        runner_up_bic_change:
          type: [number, 'null']
        legs:
          $ref: '#/components/schemas/DiagnosisLegList'
        screening_bic_change:
          type: [number, 'null']
          description: Linearised at the previous model.
        bic_change:
          type: [number, 'null']
          description: After the refit on the training stops; null when the candidate was not refitted.
        heldout_rms_before_mm:
          type: [number, 'null']
        heldout_rms_after_mm:
          type: [number, 'null']
        heldout_z:
          type: [number, 'null']
          description: Paired z statistic of the held-out squared error reduction; null when not refitted.
        accepted:
          type: boolean
        reason:
          type: string
    DiagnosisCalibratedModel:
      description: |
        A model to command corrected joints with: q = IK(geometry, pose) − joint_zero_offset_mm −
        the effects' joint corrections.
      type: object
      required: [geometry, joint_zero_offset_mm, screw_lead_mm, effects, predicted_accuracy_mm, commanding]
      properties:
        geometry:
          $ref: '#/components/schemas/Geometry'
          description: The calibrated geometry (named "<nominal name> (calibrated)").
        joint_zero_offset_mm:
          description: Legs 1 to 6.
          type: array
          minItems: 6
          maxItems: 6
          items:
            type: number
        screw_lead_mm:
          type: number
          exclusiveMinimum: 0
        effects:
          description: One entry per kept (effect, leg).
          type: array
          items:
            $ref: '#/components/schemas/CalibratedModelEffect'
        predicted_accuracy_mm:
          type: [number, 'null']
          minimum: 0
          description: The held-out RMS per coordinate of the final model.
        commanding:
          type: string
    DiagnosisResult:
      description: |
        A recording diagnosis as delivered in a job's `result` (a cancelled job has none).
        Lengths in mm, angles in degrees unless the name says otherwise; legs 1-based.
        Non-finite numbers are null. The fields after `heldout_rms_mm` are absent only when
        `cancelled` is true, which a delivered result never is.
      type: object
      required: [library_version, stops, training_stops, heldout_stops, rotation_measured, rotation_weight_mm_per_rad,
                 screw_lead_mm, cancelled, baseline, heldout_rms_mm, geometry, final, identifiability, calibration,
                 findings, selection, skipped_effects, calibrated_model, noise_floor, verdict, final_heldout_rms_mm]
      properties:
        library_version:
          type: string
        stops:
          type: integer
          minimum: 0
        training_stops:
          type: integer
          minimum: 0
        heldout_stops:
          type: integer
          minimum: 0
          description: The last stops in execution order, held out from every fit.
        rotation_measured:
          type: boolean
          description: Whether any stop measured a rotation.
        rotation_weight_mm_per_rad:
          type: [number, 'null']
          description: The weight of rotation residuals against position residuals in the final fit.
        screw_lead_mm:
          type: number
          exclusiveMinimum: 0
        cancelled:
          type: boolean
          description: Always false in a delivered result (a cancelled job has no result).
        baseline:
          $ref: '#/components/schemas/DiagnosisAnalysis'
        geometry:
          $ref: '#/components/schemas/DiagnosisAnalysis'
        final:
          $ref: '#/components/schemas/DiagnosisAnalysis'
        heldout_rms_mm:
          description: RMS per coordinate of the position residual on the held-out stops (mm).
          type: object
          required: [nominal, geometry, final]
          properties:
            nominal:
              type: [number, 'null']
              minimum: 0
            geometry:
              type: [number, 'null']
              minimum: 0
              description: After the geometric calibration on the training stops.
            final:
              type: [number, 'null']
              minimum: 0
              description: After the geometry and the kept effects.
        noise_floor:
          $ref: '#/components/schemas/DiagnosisNoiseFloor'
        verdict:
          $ref: '#/components/schemas/DiagnosisVerdict'
        final_heldout_rms_mm:
          type: [number, 'null']
          minimum: 0
          description: The final model's held-out RMS per coordinate (heldout_rms_mm.final).
        final_heldout_rms_deg:
          type: [number, 'null']
          minimum: 0
          description: Where rotations were measured, the final model's held-out RMS per rotation component (deg).
        heldout_rms_deg:
          type: object
          description: Where rotations were measured, the held-out RMS per rotation component (deg) after each stage.
          properties:
            nominal: {type: [number, 'null']}
            geometry: {type: [number, 'null']}
            final: {type: [number, 'null']}
        dictionary_size:
          type: integer
          minimum: 0
          description: Discovered candidates screened with the library.
        identifiability:
          $ref: '#/components/schemas/DiagnosisIdentifiability'
        calibration:
          $ref: '#/components/schemas/DiagnosisCalibration'
        findings:
          type: array
          items:
            $ref: '#/components/schemas/DiagnosisFinding'
        selection:
          type: array
          items:
            $ref: '#/components/schemas/DiagnosisSelectionStep'
        skipped_effects:
          description: 'Effects the recording cannot support, with why ("compliance: the recording has no load_N column").'
          type: array
          items:
            type: string
        calibrated_model:
          $ref: '#/components/schemas/DiagnosisCalibratedModel'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    # ---- commissioning ----
    PlanRequest:
      type: object
      additionalProperties: false
      description: |
        Exactly one of `preset` and `geometry`, the instrument, the workspace box to choose from and
        the effects to make identifiable; every other field has a default (docs/commissioning.md).
      oneOf:
        - required: [preset]
        - required: [geometry]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        instrument:
          type: object
          additionalProperties: false
          properties:
            kind:
              type: string
              enum: [position, pose]
              default: position
              description: 'position: a laser tracker (reflector positions); pose: the full platform pose.'
            position_noise_mm:
              type: number
              description: 1σ per position coordinate.
            rotation_noise_deg:
              type: number
              description: 1σ per angle (pose instruments).
        workspace:
          type: object
          additionalProperties: false
          description: The box around home the candidate stops are drawn from; an unreachable box is 422 at /workspace.
          properties:
            half_range_xy_mm: {type: number}
            half_range_z_mm: {type: number}
            half_range_rotation_deg: {type: number}
        effects:
          type: array
          description: The effects to plan for; unknown ones are 422 at /effects/<k>.
          items:
            type: string
            enum: [backlash, lead_scale, lead_periodic, thermal_growth]
        stops:
          type: integer
          description: Measured stops to choose (too few for the parameters is 422 at /stops).
        target_accuracy_mm:
          type: number
          description: Instead of `stops`, the smallest number of stops (up to `max_stops`) reaching this accuracy.
        max_stops:
          type: integer
          maximum: 1000
        candidates:
          type: integer
          maximum: 2000
          description: Reachable candidate poses drawn from the workspace box.
        exchange_passes: {type: integer}
        reference_every: {type: integer, description: A reference stop at home after every this many measured stops.}
        order_trials: {type: integer}
        nonlinear_draws:
          type: integer
          minimum: 0
          maximum: 10000
          description: >-
            Noise draws (antithetic pairs) of the nonlinear part of the predicted covariance (default 100);
            0 gives the linear prediction only. Outside 0..10000 is 422 at /nonlinear_draws.
        screw_lead_mm: {type: number}
        speed_mm_per_s: {type: number}
        dwell_s: {type: number}
        seed:
          type: integer
          minimum: 0
    CalibrationPlan:
      type: object
      additionalProperties: false
      required: [library_version, measured_stops, reference_stops, candidate_count, identifiable_geometric, effects,
                 indices, predicted_accuracy_mm, target, accuracy_curve, approaches, parameters, program, program_csv]
      properties:
        library_version:
          type: string
        measured_stops:
          type: integer
          minimum: 0
        reference_stops:
          type: integer
          minimum: 0
        candidate_count:
          type: integer
          minimum: 0
          description: Reachable candidate poses the stops were chosen from.
        identifiable_geometric:
          type: integer
          minimum: 0
          description: Geometric parameters the plan identifies (of 60).
        effects:
          type: array
          items:
            type: string
        indices:
          type: object
          additionalProperties: false
          description: Observability of the scaled identification Jacobian over the measured stops; null where not finite.
          required: [product_index_O1, condition_number, min_singular_value, noise_amplification_index, log_det_information,
                     rows, parameters]
          properties:
            product_index_O1: {type: [number, 'null']}
            condition_number: {type: [number, 'null']}
            min_singular_value: {type: [number, 'null']}
            noise_amplification_index: {type: [number, 'null']}
            log_det_information: {type: [number, 'null']}
            rows: {type: integer, minimum: 0}
            parameters: {type: integer, minimum: 0}
        predicted_accuracy_mm:
          type: [number, 'null']
          minimum: 0
          description: Predicted position accuracy after calibration, RMS per coordinate.
        target:
          type: object
          additionalProperties: false
          required: [reached, smallest_stops]
          properties:
            reached:
              type: boolean
            smallest_stops:
              type: integer
              minimum: 0
              description: The smallest number of stops reaching `target_accuracy_mm`; 0 without one.
        accuracy_curve:
          type: object
          additionalProperties: false
          description: Predicted accuracy after the first `first_stops`, `first_stops` + 1, ... stops of the plan.
          required: [first_stops, accuracy_mm]
          properties:
            first_stops:
              type: integer
              minimum: 0
            accuracy_mm:
              type: array
              items:
                type: [number, 'null']
        approaches:
          type: object
          additionalProperties: false
          description: Per joint, how many stops approach it moving forward and in reverse.
          required: [forward, reverse]
          properties:
            forward:
              $ref: '#/components/schemas/PerJointCount'
            reverse:
              $ref: '#/components/schemas/PerJointCount'
        parameters:
          type: array
          description: The predicted 1σ of every parameter after calibration.
          items:
            type: object
            additionalProperties: false
            required: [leg, parameter, sigma]
            properties:
              leg:
                type: integer
                minimum: 1
                maximum: 6
              parameter:
                type: string
                description: A geometric parameter (DiagnosisGeometricParameter) or a planned effect's coefficient.
              sigma:
                type: [number, 'null']
                minimum: 0
        program:
          type: array
          description: The stops in the order to run them.
          items:
            type: object
            additionalProperties: false
            required: [stop, role, t_s, q_mm, target, direction]
            properties:
              stop:
                type: integer
                minimum: 1
              role:
                type: string
                enum: [measure, reference]
              t_s:
                type: number
                minimum: 0
              q_mm:
                $ref: '#/components/schemas/JointVectorMm'
              target:
                $ref: '#/components/schemas/PoseEcho'
              direction:
                $ref: '#/components/schemas/TravelDirections'
        program_csv:
          type: string
          description: The program as CSV (stop, role, t_s, q1_mm..q6_mm, target_x_mm..target_rz_deg).
    PerJointCount:
      description: A count per joint, legs 1 to 6.
      type: array
      minItems: 6
      maxItems: 6
      items:
        type: integer
        minimum: 0
    TravelDirections:
      description: Per joint, the direction of travel into the stop (1 forward, -1 reverse).
      type: array
      minItems: 6
      maxItems: 6
      items:
        type: number
        enum: [1, -1]
    RegistrationRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry`, and the tracker recording.
      oneOf:
        - required: [preset]
        - required: [geometry]
      required: [tracker_csv]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        tracker_csv:
          type: string
          description: |
            A tracker recording (docs/commissioning.md): `q1_mm`..`q6_mm`, `reflector<k>_x_mm`,
            `_y_mm`, `_z_mm` (k = 1..8), optional `t_s` and covariates, and a `# frame: tracker` (the
            default) or `# frame: base` line before the header. At most 20000 stops. Errors are
            422 naming line and column.
        fit_geometry:
          type: boolean
          default: true
          description: Also fit the geometric parameters.
        loss:
          type: string
          enum: [huber, cauchy]
        loss_scale:
          type: number
        reject_sigma:
          type: number
        reflector_guess_P_mm:
          type: array
          description: Start values of the reflector positions in the platform frame P, one per reflector.
          items:
            $ref: '#/components/schemas/PositionMm'
    Registration:
      type: object
      additionalProperties: false
      required: [library_version, tracker_to_base, reflectors, identifiable_count, unidentifiable_count, residual_sigma_mm,
                 inlier_rms_mm, measurements, rejected, iterations, converged, geometry_delta, recording_csv]
      properties:
        library_version:
          type: string
        tracker_to_base:
          description: 'The tracker frame T in B (X_BT) with its 1σ; the identity for a `frame: base` recording.'
          type: object
          additionalProperties: false
          required: [position_mm, rotation_deg, sigma]
          properties:
            position_mm:
              $ref: '#/components/schemas/PositionMm'
            rotation_deg:
              $ref: '#/components/schemas/RotationDeg'
            sigma:
              type: object
              additionalProperties: false
              required: [position_mm, rotation_deg]
              properties:
                position_mm:
                  $ref: '#/components/schemas/PositionMm'
                rotation_deg:
                  $ref: '#/components/schemas/RotationDeg'
        reflectors:
          type: array
          items:
            type: object
            additionalProperties: false
            required: [position_P_mm, sigma_mm]
            properties:
              position_P_mm:
                $ref: '#/components/schemas/PositionMm'
              sigma_mm:
                $ref: '#/components/schemas/PositionMm'
        identifiable_count:
          type: integer
          minimum: 0
        unidentifiable_count:
          type: integer
          minimum: 0
        residual_sigma_mm:
          type: number
          minimum: 0
        inlier_rms_mm:
          type: number
          minimum: 0
        measurements:
          type: integer
          minimum: 0
          description: Reflector measurements used.
        rejected:
          type: array
          description: The measurements rejected as outliers (1-based stop and reflector, file line).
          items:
            type: object
            additionalProperties: false
            required: [stop, reflector, line, residual_mm]
            properties:
              stop: {type: integer, minimum: 1}
              reflector: {type: integer, minimum: 1}
              line: {type: integer, minimum: 1}
              residual_mm: {type: number, minimum: 0}
        iterations:
          type: integer
          minimum: 0
        converged:
          type: boolean
        geometry_delta:
          type: array
          description: The fitted geometric parameters that are not zero.
          items:
            type: object
            additionalProperties: false
            required: [leg, parameter, value]
            properties:
              leg:
                type: integer
                minimum: 1
                maximum: 6
              parameter:
                $ref: '#/components/schemas/DiagnosisGeometricParameter'
              value:
                type: number
        recording_csv:
          type: string
          description: The base-frame recording that POST /api/v1/diagnoses reads.
    CalibratedModelEffect:
      type: object
      additionalProperties: false
      required: [effect, leg, coefficients, coefficient_names]
      properties:
        effect:
          type: string
        leg:
          type: [integer, 'null']
          minimum: 1
          maximum: 6
          description: null for a term that is not one leg's.
        kind:
          type: string
          enum: [discovered]
        site:
          type: string
        formula:
          type: string
        constant:
          type: object
          additionalProperties: false
          required: [name, value]
          properties:
            name: {type: string}
            value: {type: number}
        coefficients:
          type: array
          items:
            type: number
        coefficient_names:
          type: array
          items:
            type: string
    CalibratedModelInput:
      description: |
        A calibrated model as a diagnosis writes it (DiagnosisCalibratedModel); `geometry` and
        `joint_zero_offset_mm` are required, discovered terms are not read back. A model from
        another nominal geometry is 422 at `.../geometry`.
      type: object
      additionalProperties: false
      required: [geometry, joint_zero_offset_mm]
      properties:
        geometry:
          $ref: '#/components/schemas/Geometry'
        joint_zero_offset_mm:
          type: array
          minItems: 6
          maxItems: 6
          items:
            type: number
        screw_lead_mm:
          type: number
          exclusiveMinimum: 0
        effects:
          type: array
          items:
            $ref: '#/components/schemas/CalibratedModelEffect'
        predicted_accuracy_mm:
          type: [number, 'null']
          minimum: 0
        commanding:
          type: string
    ExportFormat:
      type: string
      description: A controller export format (docs/commissioning.md).
      enum: [linuxcnc_type0, linuxcnc_type1, sinumerik, twincat, csv, plc_thermal, geometry_json, kinematics_parameters]
    CompensationRequest:
      type: object
      additionalProperties: false
      description: Exactly one of `preset` and `geometry` (the nominal geometry), and exactly one of `calibrated_model` and `diagnosis`.
      allOf:
        - oneOf:
            - required: [preset]
            - required: [geometry]
        - oneOf:
            - required: [calibrated_model]
            - required: [diagnosis]
      properties:
        preset:
          type: string
          description: A preset name (GET /api/v1/presets); an unknown name is 422 at /preset.
          examples: [paper-prototype]
        geometry:
          $ref: '#/components/schemas/Geometry'
        calibrated_model:
          $ref: '#/components/schemas/CalibratedModelInput'
        diagnosis:
          description: A whole diagnosis report (its `calibrated_model` is read, the rest ignored) or a calibrated model.
          oneOf:
            - type: object
              additionalProperties: true
              required: [calibrated_model]
              properties:
                calibrated_model:
                  $ref: '#/components/schemas/CalibratedModelInput'
            - $ref: '#/components/schemas/CalibratedModelInput'
        poses:
          type: array
          maxItems: 100000
          description: Poses to command; their corrected joints are `commands`, in order.
          items:
            $ref: '#/components/schemas/Pose'
        context:
          type: object
          additionalProperties: false
          description: The signals the effects need at these poses.
          properties:
            direction_of_travel: {type: integer, enum: [1, -1]}
            temperature_rise_K: {type: number}
            running_time_h: {type: number}
            load_N: {type: number}
        rows:
          type: integer
          minimum: 2
          maximum: 256
          description: Rows of each joint's table over its stroke.
        reference_temperature_C:
          type: number
        formats:
          type: array
          items:
            $ref: '#/components/schemas/ExportFormat'
    Compensation:
      type: object
      additionalProperties: false
      required: [library_version, export]
      properties:
        library_version:
          type: string
        commands:
          type: array
          description: Only when `poses` were given; one per pose, in order.
          items:
            $ref: '#/components/schemas/CompensatedCommand'
        export:
          $ref: '#/components/schemas/CompensationExport'
    CompensatedCommand:
      type: object
      additionalProperties: false
      required: [target, nominal_q_mm, q_mm, direction, error]
      properties:
        target:
          $ref: '#/components/schemas/PoseEcho'
        nominal_q_mm:
          $ref: '#/components/schemas/JointVectorMm'
        q_mm:
          description: The corrected joint commands; null when the pose cannot be commanded (see error).
          oneOf:
            - $ref: '#/components/schemas/JointVectorMm'
            - type: 'null'
        direction:
          $ref: '#/components/schemas/TravelDirections'
        error:
          type: [string, 'null']
          description: Why the pose cannot be commanded (unreachable or beyond a stroke); null when it can.
    CompensationExport:
      type: object
      additionalProperties: false
      required: [tables, thermal, pose_dependent, joint_zero_offset_mm, reference_temperature_C, calibrated_geometry, files]
      properties:
        tables:
          type: array
          description: One per joint.
          items:
            type: object
            additionalProperties: false
            required: [leg, rows, step_mm, nominal_range_mm, max_abs_trim_mm, dead_band_mm, interpolation_error_mm]
            properties:
              leg: {type: integer, minimum: 1, maximum: 6}
              rows: {type: integer, minimum: 2}
              step_mm: {type: number}
              nominal_range_mm:
                type: array
                minItems: 2
                maxItems: 2
                items: {type: number}
              max_abs_trim_mm: {type: number, minimum: 0}
              dead_band_mm: {type: number}
              interpolation_error_mm: {type: number, minimum: 0}
        thermal:
          type: array
          description: Thermal terms as offset + slope per axis, for a PLC.
          items:
            type: object
            additionalProperties: false
            required: [leg, slope, unit, offset_mm]
            properties:
              leg: {type: integer, minimum: 1, maximum: 6}
              slope: {type: number}
              unit: {type: string, enum: [mm_per_K, mm_per_h]}
              offset_mm: {type: number}
        pose_dependent:
          type: array
          description: Terms no per-joint table can hold (they depend on the load and the pose), one sentence each.
          items:
            type: string
        joint_zero_offset_mm:
          $ref: '#/components/schemas/JointVectorMm'
        reference_temperature_C:
          type: number
        calibrated_geometry:
          $ref: '#/components/schemas/Geometry'
        files:
          type: array
          description: The files of the formats asked for.
          items:
            type: object
            additionalProperties: false
            required: [format, manual_section, file_name, text]
            properties:
              format:
                $ref: '#/components/schemas/ExportFormat'
              manual_section:
                type: string
                description: Where the controller's manual describes the file.
              file_name:
                type: string
              text:
                type: string
    # ---- recording assembly ----
    AssemblyRequest:
      type: object
      additionalProperties: false
      required: [joints, measurements]
      properties:
        joints:
          type: object
          additionalProperties: false
          required: [text]
          properties:
            text: {type: string, description: LinuxCNC halsampler output or a CSV with a header}
            name: {type: string, description: 'file name for messages (default "joints")'}
            format: {type: string, enum: [auto, halsampler, csv], default: auto}
            period_s: {type: number, exclusiveMinimum: 0, default: 0.001, description: halsampler thread period}
            columns:
              type: array
              items: {type: string}
              description: 'halsampler pins in order: q1_mm..q6_mm, "-" to skip, other names are channels'
            column_mapping:
              type: object
              additionalProperties: {type: string}
              description: CSV roles (t_s, q1_mm..q6_mm) to header names
            time_scale_s: {type: number, exclusiveMinimum: 0, default: 1}
        measurements:
          type: object
          additionalProperties: false
          required: [text]
          properties:
            text: {type: string, description: 'tracker CSV: t_s, x_mm, y_mm, z_mm, optional rx_deg, ry_deg, rz_deg, quality, valid'}
            name: {type: string}
            column_mapping:
              type: object
              additionalProperties: {type: string}
            time_scale_s: {type: number, exclusiveMinimum: 0, default: 1}
            min_quality: {type: number, default: 0.5}
        covariates:
          type: object
          additionalProperties: false
          required: [text]
          properties:
            text: {type: string, description: 'CSV: t_s and numeric columns such as temp_C'}
            name: {type: string}
            clock: {type: string, enum: [joints, measurements], default: joints}
        options:
          type: object
          additionalProperties: false
          properties:
            still_tolerance_mm: {type: number, exclusiveMinimum: 0, default: 0.002}
            min_dwell_s: {type: number, exclusiveMinimum: 0, default: 1}
            clock: {type: string, enum: [offset_and_drift, offset, shared], default: offset_and_drift}
            max_clock_offset_s: {type: number, minimum: 0, default: 0}
            min_settle_s: {type: number, minimum: 0, default: 0}
            settle_band_sigma: {type: number, exclusiveMinimum: 0, default: 5}
            end_guard_s: {type: number, minimum: 0, default: 0}
            min_samples: {type: integer, minimum: 2, default: 5}
            min_valid_fraction: {type: number, minimum: 0, maximum: 1, default: 0.5}
            max_spread_mm: {type: number, minimum: 0, default: 0}
            max_creep_mm: {type: number, minimum: 0, default: 0}
    AssembledRecording:
      type: object
      additionalProperties: false
      required: [recording_csv, report]
      properties:
        recording_csv:
          type: string
          description: Every stop a row (rejected ones with empty pose cells), with `dwell_s`, `n_samples`, `x_sd_mm` ... `rz_sd_deg`.
        report:
          $ref: '#/components/schemas/AssemblyReport'
    AssemblyReport:
      type: object
      additionalProperties: false
      required: [joints_source, measurements_source, joint_samples, instrument_samples, instrument_bad_samples,
                 joint_period_s, instrument_period_s, clock, stops_found, stops_accepted, stops_rejected, rejections,
                 settle_median_s, settle_max_s, instrument_noise_mm, max_spread_mm, max_creep_mm, covariates, stops]
      properties:
        joints_source: {type: string}
        measurements_source: {type: string}
        joint_samples: {type: integer, minimum: 0}
        instrument_samples: {type: integer, minimum: 0}
        instrument_bad_samples: {type: integer, minimum: 0}
        joint_period_s: {type: number}
        instrument_period_s: {type: number}
        clock:
          type: object
          additionalProperties: false
          description: 'The clock fit: controller time = offset + (1 + drift) x instrument time, with standard errors.'
          required: [model, offset_s, offset_sigma_s, drift_ppm, drift_sigma_ppm, centre_instrument_s, centre_offset_sigma_s,
                     residual_rms_s, onsets_joint, onsets_instrument, onsets_used, onsets_rejected, ambiguous]
          properties:
            model: {type: string, enum: [offset_and_drift, offset, shared]}
            offset_s: {type: number}
            offset_sigma_s: {type: number}
            drift_ppm: {type: number}
            drift_sigma_ppm: {type: number}
            centre_instrument_s: {type: number}
            centre_offset_sigma_s: {type: number}
            residual_rms_s: {type: number}
            onsets_joint: {type: integer, minimum: 0}
            onsets_instrument: {type: integer, minimum: 0}
            onsets_used: {type: integer, minimum: 0}
            onsets_rejected: {type: integer, minimum: 0}
            ambiguous: {type: boolean}
        stops_found: {type: integer, minimum: 0}
        stops_accepted: {type: integer, minimum: 0}
        stops_rejected: {type: integer, minimum: 0}
        rejections:
          type: object
          description: Rejected stops per kind of reason (the reason's text before its colon).
          additionalProperties: {type: integer, minimum: 1}
        settle_median_s: {type: number}
        settle_max_s: {type: number}
        instrument_noise_mm: {type: number}
        max_spread_mm: {type: number}
        max_creep_mm: {type: number}
        covariates: {type: array, items: {type: string}}
        stops:
          type: array
          items:
            $ref: '#/components/schemas/AssembledStop'
    AssembledStop:
      type: object
      additionalProperties: false
      description: One stop found in the joint trace; the sample statistics are null when no valid sample fell in its window.
      required: [stop, start_s, end_s, dwell_s, lines, q_mm, settle_s, window_s, samples, bad_samples, sd, creep_mm,
                 creep_sigma_mm, accepted, reason]
      properties:
        stop: {type: integer, minimum: 1}
        start_s: {type: number}
        end_s: {type: number}
        dwell_s: {type: number}
        lines:
          type: array
          description: The first and last line of the stop in the joint trace.
          minItems: 2
          maxItems: 2
          items: {type: integer}
        q_mm:
          $ref: '#/components/schemas/JointVectorMm'
        settle_s: {type: [number, 'null']}
        window_s:
          type: [array, 'null']
          description: The averaging window (instrument-clock seconds mapped to the controller's).
          minItems: 2
          maxItems: 2
          items: {type: number}
        samples: {type: integer, minimum: 0}
        bad_samples: {type: integer, minimum: 0}
        sd:
          type: [array, 'null']
          description: Standard deviation of the averaged samples, x_mm, y_mm, z_mm, rx_deg, ry_deg, rz_deg.
          minItems: 6
          maxItems: 6
          items: {type: number}
        creep_mm: {type: [number, 'null']}
        creep_sigma_mm: {type: [number, 'null']}
        accepted: {type: boolean}
        reason: {type: string, description: Why the stop was rejected; empty when accepted.}
    # ---- checks (issue 17) ----
    LimitQuantity:
      type: string
      description: |
        What a limit bounds, over the budget's workspace (docs/check.md). Each quantity has one
        limit field whose name carries its unit and direction (max: value <= limit passes; min:
        value >= limit passes):
        monte_carlo_horizontal_max (max_mm: max over poses and samples of |(dx, dy)|),
        monte_carlo_horizontal_quantile (max_mm and quantile: max over poses of the upper
        confidence bound of the pose's quantile of |(dx, dy)|), monte_carlo_vertical_max (max_mm,
        |dz|), monte_carlo_vertical_quantile (max_mm and quantile, |dz|), monte_carlo_rotation_max
        (max_deg, the largest of |rx|, |ry|, |rz|), first_order_horizontal (max_mm, the first-order
        worst-case bound of |(dx, dy)|), first_order_vertical (max_mm), first_order_rotation
        (max_deg), first_order_amplification (max_mm_per_mm, worst-case horizontal deviation per mm
        of the largest length tolerance), joint_error_amplification (max_mm_per_mm, horizontal
        displacement per mm of one joint error), condition_number (max, of J_q_x with its angular
        columns scaled), unreachable_poses (max_poses), reach_bar_angle (min_deg, the bar's angle
        to the plane normal to its axis; 0 is the reach limit), stroke_margin (min_mm, to either
        stroke end, home included), ball_joint_angle (max_deg, swivel from the home direction),
        bar_clearance (min_mm, between two bars' centre lines), predicted_accuracy (max_mm, the
        calibrated model's held-out RMS per coordinate; needs `calibrated_model` or `recording_csv`).
      enum: [monte_carlo_horizontal_max, monte_carlo_horizontal_quantile, monte_carlo_vertical_max,
             monte_carlo_vertical_quantile, monte_carlo_rotation_max, first_order_horizontal,
             first_order_vertical, first_order_rotation, first_order_amplification,
             joint_error_amplification, condition_number, unreachable_poses, reach_bar_angle,
             stroke_margin, ball_joint_angle, bar_clearance, predicted_accuracy]
    BudgetLimit:
      description: |
        One named limit: its quantity (LimitQuantity) and exactly the limit field of that
        quantity, whose name carries its unit and direction (`max_mm` for an upper limit in mm and
        so on; any other field is refused). Limits must be finite; upper limits positive
        (unreachable_poses may be 0), lower limits non-negative except reach_bar_angle (-90..90)
        and stroke_margin, which may be negative; a condition number limit is at least 1.
      oneOf:
        - $ref: '#/components/schemas/MaxMmLimit'
        - $ref: '#/components/schemas/QuantileLimit'
        - $ref: '#/components/schemas/MaxDegLimit'
        - $ref: '#/components/schemas/AmplificationLimit'
        - $ref: '#/components/schemas/ConditionNumberLimit'
        - $ref: '#/components/schemas/UnreachablePosesLimit'
        - $ref: '#/components/schemas/ReachBarAngleLimit'
        - $ref: '#/components/schemas/MinMmLimit'
      discriminator:
        propertyName: quantity
        mapping:
          monte_carlo_horizontal_max: '#/components/schemas/MaxMmLimit'
          monte_carlo_vertical_max: '#/components/schemas/MaxMmLimit'
          first_order_horizontal: '#/components/schemas/MaxMmLimit'
          first_order_vertical: '#/components/schemas/MaxMmLimit'
          predicted_accuracy: '#/components/schemas/MaxMmLimit'
          monte_carlo_horizontal_quantile: '#/components/schemas/QuantileLimit'
          monte_carlo_vertical_quantile: '#/components/schemas/QuantileLimit'
          monte_carlo_rotation_max: '#/components/schemas/MaxDegLimit'
          first_order_rotation: '#/components/schemas/MaxDegLimit'
          ball_joint_angle: '#/components/schemas/MaxDegLimit'
          first_order_amplification: '#/components/schemas/AmplificationLimit'
          joint_error_amplification: '#/components/schemas/AmplificationLimit'
          condition_number: '#/components/schemas/ConditionNumberLimit'
          unreachable_poses: '#/components/schemas/UnreachablePosesLimit'
          reach_bar_angle: '#/components/schemas/ReachBarAngleLimit'
          stroke_margin: '#/components/schemas/MinMmLimit'
          bar_clearance: '#/components/schemas/MinMmLimit'
    MaxMmLimit:
      description: An upper limit in mm on a deviation or the predicted accuracy.
      type: object
      additionalProperties: false
      required: [name, quantity, max_mm]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {type: string, enum: [monte_carlo_horizontal_max, monte_carlo_vertical_max, first_order_horizontal, first_order_vertical, predicted_accuracy]}
        description:
          type: string
        max_mm: {type: number, exclusiveMinimum: 0}
    QuantileLimit:
      description: An upper limit in mm on the upper confidence bound of a quantile of the Monte Carlo deviation.
      type: object
      additionalProperties: false
      required: [name, quantity, quantile, max_mm]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {type: string, enum: [monte_carlo_horizontal_quantile, monte_carlo_vertical_quantile]}
        description:
          type: string
        quantile: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "e.g. 0.99"}
        max_mm: {type: number, exclusiveMinimum: 0}
    MaxDegLimit:
      description: An upper limit in degrees on a rotation deviation or the ball joints' swivel.
      type: object
      additionalProperties: false
      required: [name, quantity, max_deg]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {type: string, enum: [monte_carlo_rotation_max, first_order_rotation, ball_joint_angle]}
        description:
          type: string
        max_deg: {type: number, exclusiveMinimum: 0}
    AmplificationLimit:
      description: An upper limit on an error amplification (mm of horizontal deviation per mm).
      type: object
      additionalProperties: false
      required: [name, quantity, max_mm_per_mm]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {type: string, enum: [first_order_amplification, joint_error_amplification]}
        description:
          type: string
        max_mm_per_mm: {type: number, exclusiveMinimum: 0}
    ConditionNumberLimit:
      description: An upper limit on the condition number of J_q_x (angular columns scaled).
      type: object
      additionalProperties: false
      required: [name, quantity, max]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {const: condition_number}
        description:
          type: string
        max: {type: number, minimum: 1}
    UnreachablePosesLimit:
      description: An upper limit on the number of workspace poses the candidate cannot reach.
      type: object
      additionalProperties: false
      required: [name, quantity, max_poses]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {const: unreachable_poses}
        description:
          type: string
        max_poses: {type: integer, minimum: 0}
    ReachBarAngleLimit:
      description: A lower limit on the bars' angle to the plane normal to their axis (0 is the reach limit).
      type: object
      additionalProperties: false
      required: [name, quantity, min_deg]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {const: reach_bar_angle}
        description:
          type: string
        min_deg: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
    MinMmLimit:
      description: "A lower limit in mm: the stroke margin (may be negative) or the bars' clearance."
      type: object
      additionalProperties: false
      required: [name, quantity, min_mm]
      properties:
        name:
          $ref: '#/components/schemas/LimitName'
        quantity: {type: string, enum: [stroke_margin, bar_clearance]}
        description:
          type: string
        min_mm: {type: number}
    LimitName:
      type: string
      minLength: 1
      description: Unique within the budget; the JUnit test case name.
    AccuracyBudget:
      description: |
        The accuracy a candidate geometry must meet (`hexaglide check --budget FILE`, examples in
        examples/check/). The quantile limits are distribution-free upper confidence bounds per
        pose: with n samples per pose, the bound of the q quantile at confidence c is the smallest
        order statistic X_(r) with P(Binomial(n, q) >= r) <= 1 - c; it exists only when
        1 - q^n >= c, so a budget whose samples_per_pose is below that (299 for 0.99 at 95 %) is
        refused with the number needed.
      type: object
      additionalProperties: false
      required: [tolerances, workspace, limits]
      properties:
        name:
          type: string
        description:
          type: string
        tolerances:
          $ref: '#/components/schemas/Tolerances'
        workspace:
          $ref: '#/components/schemas/Workspace'
        workspace_origin:
          type: string
          enum: [base, home]
          default: base
          description: base, the poses are absolute in B; home, they are offsets from each candidate's home position.
        monte_carlo:
          type: object
          additionalProperties: false
          properties:
            samples_per_pose:
              type: integer
              minimum: 1
              maximum: 100000
              default: 300
            seed:
              type: integer
              minimum: 0
              default: 1
              description: The same for every candidate (common random numbers).
            confidence:
              type: number
              minimum: 0.5
              maximum: 0.9999
              default: 0.95
            threads:
              type: integer
              minimum: 0
              maximum: 1024
              default: 0
        limits:
          type: array
          minItems: 1
          items:
            $ref: '#/components/schemas/BudgetLimit'
    CheckRequest:
      type: object
      additionalProperties: false
      required: [budget, candidates]
      properties:
        budget:
          $ref: '#/components/schemas/AccuracyBudget'
        candidates:
          type: array
          minItems: 1
          maxItems: 64
          items:
            $ref: '#/components/schemas/Candidate'
        calibrated_model:
          description: |
            A calibrated model (hexaglide diagnose --save-model, DiagnosisCalibratedModel); its
            predicted_accuracy_mm feeds predicted_accuracy limits, its geometry is validated, its
            other fields are not read. Not with recording_csv.
          type: object
          additionalProperties: true
          required: [predicted_accuracy_mm]
          properties:
            predicted_accuracy_mm:
              type: number
              minimum: 0
            geometry:
              $ref: '#/components/schemas/Geometry'
        recording_csv:
          type: string
          description: |
            A recording (the format of a diagnosis request) diagnosed against each candidate; the
            diagnosis' predicted accuracy feeds predicted_accuracy limits. Not with calibrated_model.
    LimitResult:
      type: object
      required: [name, quantity, unit, bound, limit, limit_key, measured, margin, passed, where, pose, at_home, detail]
      properties:
        name:
          type: string
        quantity:
          $ref: '#/components/schemas/LimitQuantity'
        unit:
          type: string
          enum: [mm, deg, mm/mm, '1', poses]
        bound:
          type: string
          enum: [upper, lower]
        limit:
          type: number
        limit_key:
          type: string
        quantile:
          type: number
        measured:
          type: [number, 'null']
          description: The worst case over the workspace, in `unit`; null when it could not be computed (see detail), which fails the limit.
        margin:
          type: [number, 'null']
          description: How far inside the limit (limit - measured for an upper bound, measured - limit for a lower one); negative, broken by that much.
        passed:
          type: boolean
        where:
          type: string
          description: The worst case's pose, leg, bars or sample ("pose 12, leg 3", "pose 84, sample 17").
        pose:
          description: The workspace pose of the worst case (absolute, in B), null when not at a workspace pose.
          oneOf:
            - type: 'null'
            - type: object
              required: [index, position_mm, rotation_deg]
              properties:
                index:
                  type: integer
                  minimum: 0
                  description: Index into the budget's workspace poses.
                position_mm:
                  $ref: '#/components/schemas/PositionMm'
                rotation_deg:
                  $ref: '#/components/schemas/RotationDeg'
        at_home:
          type: boolean
        detail:
          type: string
        quantile_estimate:
          type: [number, 'null']
          description: Quantile limits, the nearest-rank estimate at the worst pose (measured is its upper confidence bound).
        samples:
          type: integer
          description: Quantile limits, the converged samples at the worst pose.
    CandidateCheck:
      type: object
      required: [name, passed, failed_limits, unreachable_poses, limits]
      properties:
        name:
          type: string
        passed:
          type: boolean
        failed_limits:
          type: integer
          minimum: 0
        unreachable_poses:
          type: integer
          minimum: 0
        limits:
          type: array
          items:
            $ref: '#/components/schemas/LimitResult'
    CheckResult:
      type: object
      required: [library_version, budget, passed, candidates]
      properties:
        library_version:
          type: string
        budget:
          type: object
          required: [name, seed, samples_per_pose, confidence, workspace_origin, poses, tolerances]
          properties:
            name:
              type: string
            seed:
              $ref: '#/components/schemas/Seed'
            samples_per_pose:
              type: integer
            confidence:
              type: number
            workspace_origin:
              type: string
              enum: [base, home]
            poses:
              type: integer
            tolerances:
              $ref: '#/components/schemas/Tolerances'
        passed:
          type: boolean
          description: Every candidate meets every limit.
        candidates:
          type: array
          items:
            $ref: '#/components/schemas/CandidateCheck'
        input_hash:
          $ref: '#/components/schemas/InputHash'
    # ---- jobs ----
    JobId:
      type: string
      description: 32 lowercase hex digits.
      pattern: '^[0-9a-f]{32}$'
    InputHash:
      type: string
      description: SHA-256 (lowercase hex) of the request JSON as re-serialised by the server (keys sorted, no spaces).
      pattern: '^[0-9a-f]{64}$'
    JobState:
      type: string
      enum: [queued, running, succeeded, failed, cancelled, interrupted]
      description: interrupted, the server stopped while the job was queued or running; resubmit its request.
    JobKind:
      type: string
      enum: [studies, evaluations, maps, optimizations, diagnoses, checks]
    JobAccepted:
      type: object
      required: [id, state, location, input_hash, seed]
      properties:
        id:
          $ref: '#/components/schemas/JobId'
        state:
          const: queued
        location:
          type: string
          description: Path of the job (also in the Location header).
        input_hash:
          $ref: '#/components/schemas/InputHash'
        seed:
          $ref: '#/components/schemas/Seed'
          description: The request's seed (its default if absent; `search.seed` for an optimization); always 0 for a map or a diagnosis, which draw no random numbers.
    JobProgress:
      description: How far a job is (studies, maps, diagnoses, checks; they report no best so far).
      type: object
      additionalProperties: false
      required: [fraction, stage, best_so_far]
      properties:
        fraction:
          $ref: '#/components/schemas/ProgressFraction'
        stage:
          $ref: '#/components/schemas/ProgressStage'
        best_so_far:
          type: 'null'
    EvaluationProgress:
      description: How far an evaluation is, and the best candidate evaluated so far.
      type: object
      additionalProperties: false
      required: [fraction, stage, best_so_far]
      properties:
        fraction:
          $ref: '#/components/schemas/ProgressFraction'
        stage:
          $ref: '#/components/schemas/ProgressStage'
        best_so_far:
          description: The best candidate evaluated so far; null before there is one and once the job has succeeded.
          oneOf:
            - type: 'null'
            - type: object
              additionalProperties: false
              required: [index, name, monte_carlo_max_horizontal_mm]
              properties:
                index:
                  type: integer
                  minimum: 0
                name:
                  type: string
                monte_carlo_max_horizontal_mm:
                  type: number
                  minimum: 0
    OptimizationProgress:
      description: How far an optimization is, and the search's best so far.
      type: object
      additionalProperties: false
      required: [fraction, stage, best_so_far]
      properties:
        fraction:
          $ref: '#/components/schemas/ProgressFraction'
        stage:
          $ref: '#/components/schemas/ProgressStage'
        best_so_far:
          description: The search's best so far; null before there is one and once the job has succeeded.
          oneOf:
            - type: 'null'
            - $ref: '#/components/schemas/OptimizationBestSoFar'
    ProgressFraction:
      type: number
      minimum: 0
      maximum: 1
    ProgressStage:
      type: string
      description: 'What is being computed ("queued", "starting", "Monte Carlo study: pose 776 of 3721", "candidate 2 of 3 (name): reachability", "deviation map: point 16 of 27", "geometry search: 120 evaluations", "selecting effects", "done", ...).'
    JobError:
      description: >-
        A failed job's problem (as Problem but without instance); 422 with errors for refused input, or 500
        (job-abandoned: on a shared job store, every worker that claimed the job stopped before finishing it).
      type: object
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          enum: [/problems/invalid-input, /problems/internal-error, /problems/job-abandoned]
        title:
          type: string
        status:
          type: integer
          enum: [422, 500]
        detail:
          type: string
        errors:
          type: array
          items:
            $ref: '#/components/schemas/FieldError'
    JobStatus:
      description: |
        What every job's status has; the per-kind schemas (StudyJobStatus, ...) add `progress`,
        `result` and `request` of their kind.
      type: object
      required: [id, kind, state, location, created_at, updated_at, input_hash, seed, library_version]
      properties:
        id:
          $ref: '#/components/schemas/JobId'
        kind:
          $ref: '#/components/schemas/JobKind'
        state:
          $ref: '#/components/schemas/JobState'
        location:
          type: string
        created_at:
          type: string
          format: date-time
          description: RFC 3339, UTC, millisecond precision.
        updated_at:
          type: string
          format: date-time
        input_hash:
          $ref: '#/components/schemas/InputHash'
        seed:
          $ref: '#/components/schemas/Seed'
        library_version:
          type: string
          description: Version of the library serving this answer.
        error:
          $ref: '#/components/schemas/JobError'
          description: Only when failed.
        detail:
          type: string
          description: Only when interrupted, says to resubmit.
    StudyJobStatus:
      description: A studies job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: studies
            progress:
              $ref: '#/components/schemas/JobProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              $ref: '#/components/schemas/StudyResult'
              description: Only when succeeded.
            request:
              $ref: '#/components/schemas/StudyRequest'
    EvaluationJobStatus:
      description: A evaluations job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: evaluations
            progress:
              $ref: '#/components/schemas/EvaluationProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              $ref: '#/components/schemas/EvaluationResult'
              description: Only when succeeded.
            request:
              $ref: '#/components/schemas/EvaluationRequest'
    MapJobStatus:
      description: A maps job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: maps
            progress:
              $ref: '#/components/schemas/JobProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              description: Only when succeeded; `kind` says which map.
              oneOf:
                - $ref: '#/components/schemas/DeviationMapResult'
                - $ref: '#/components/schemas/ConditioningMapResult'
              discriminator:
                propertyName: kind
                mapping:
                  deviation: '#/components/schemas/DeviationMapResult'
                  conditioning: '#/components/schemas/ConditioningMapResult'
            request:
              $ref: '#/components/schemas/MapRequest'
    OptimizationJobStatus:
      description: A optimizations job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: optimizations
            progress:
              $ref: '#/components/schemas/OptimizationProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              $ref: '#/components/schemas/OptimizationResult'
              description: Only when succeeded.
            request:
              $ref: '#/components/schemas/OptimizationRequest'
    DiagnosisJobStatus:
      description: A diagnoses job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: diagnoses
            progress:
              $ref: '#/components/schemas/JobProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              $ref: '#/components/schemas/DiagnosisResult'
              description: Only when succeeded.
            request:
              $ref: '#/components/schemas/DiagnosisRequest'
    CheckJobStatus:
      description: A checks job (JobStatus) with its kind's progress, result and request.
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          required: [kind, request]
          properties:
            kind:
              const: checks
            progress:
              $ref: '#/components/schemas/JobProgress'
              description: While queued or running, and when succeeded (fraction 1, stage "done").
            result:
              $ref: '#/components/schemas/CheckResult'
              description: Only when succeeded.
            request:
              $ref: '#/components/schemas/CheckRequest'
    JobSummary:
      type: object
      required: [id, state, location, created_at, updated_at, input_hash, seed]
      properties:
        id:
          $ref: '#/components/schemas/JobId'
        state:
          $ref: '#/components/schemas/JobState'
        location:
          type: string
        created_at:
          type: string
          format: date-time
        updated_at:
          type: string
          format: date-time
        input_hash:
          $ref: '#/components/schemas/InputHash'
        seed:
          $ref: '#/components/schemas/Seed'
    JobList:
      type: object
      required: [jobs]
      properties:
        jobs:
          type: array
          description: Newest first, at most 100.
          maxItems: 100
          items:
            $ref: '#/components/schemas/JobSummary'
    JobCancellation:
      type: object
      required: [id, state]
      properties:
        id:
          type: string
        state:
          type: string
          enum: [cancelled, cancelling]
    # ---- problems ----
    Problem:
      description: RFC 9457 problem details.
      type: object
      required: [type, title, status, detail, instance]
      properties:
        type:
          type: string
          format: uri-reference
          description: /problems/<title in lower case, non-alphanumerics as '-'>, e.g. /problems/not-found.
        title:
          type: string
        status:
          type: integer
          minimum: 400
          maximum: 599
        detail:
          type: string
        instance:
          type: string
          description: The request path.
    FieldError:
      type: object
      required: [pointer, value, reason]
      properties:
        pointer:
          type: string
          description: RFC 6901 JSON pointer into the submitted document ("" for the whole document).
        value:
          type: string
          description: The refused value as short text (at most about 80 characters), or "missing".
        reason:
          type: string
    InvalidInputProblem:
      allOf:
        - $ref: '#/components/schemas/Problem'
        - type: object
          required: [errors]
          properties:
            type:
              const: /problems/invalid-input
            title:
              const: Invalid input
            status:
              enum: [400, 422]
            errors:
              type: array
              minItems: 1
              items:
                $ref: '#/components/schemas/FieldError'
