openapi: 3.1.0
jsonSchemaDialect: https://spec.openapis.org/oas/3.1/dialect/base
info:
  title: Hexaglide design service
  version: 0.1.0
  summary: Kinematics, motions, workspace maps, tolerance studies, candidate evaluations and geometry optimizations for a Hexaglide parallel platform.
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

    **Refusals before routing.** Before any route is looked up, and for every method and path:
    - a request with a `Transfer-Encoding` header (chunked bodies) is refused with **400**
      ("Transfer-Encoding not accepted"): send a `Content-Length` instead;
    - a request with a `Content-Encoding` header (compressed bodies) is refused with **415**
      ("Content-Encoding not accepted");
    - a POST, PUT or PATCH without `Content-Length` is refused with **411** ("Length required");
    - a `Content-Length` that is not a decimal number is refused with **400** ("Bad Content-Length");
    - a `Content-Length` above the payload limit (8 MiB = 8388608 bytes by default) is refused with
      **413** ("Payload too large") and `Connection: close`, before the body is read.

    A path that is not listed here, or a listed path with a method not listed for it, is 404
    (problem+json; the server does not answer 405), except that the static web page is served
    under / when the server has a web directory. HEAD is answered like GET; OPTIONS is 404.
    A request URI longer than 8192 bytes is 414.
    Every response carries `X-Content-Type-Options: nosniff` and `Cache-Control: no-store`.

    **Jobs.** Studies, evaluations, maps and optimizations can take minutes, so POST answers
    202 with a `Location` of the job; poll it with GET until `state` is `succeeded`, `failed`,
    `cancelled` or `interrupted`. Jobs are durable (SQLite in the data directory): finished
    results survive a restart; jobs that were queued or running when the server stopped are
    `interrupted` and keep their request, so they can be resubmitted. At most 16 jobs wait in the queue by default;
    beyond that POST answers 503 with `Retry-After`.
servers:
  - url: /
    description: The server that serves this document.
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
paths:
  /api/v1/health:
    get:
      tags: [service]
      operationId: getHealth
      summary: Liveness and job queue occupancy
      description: Always 200 while the server is serving; reports how many jobs wait in the queue.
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
        '404':
          $ref: '#/components/responses/NotFound'
        '409':
          $ref: '#/components/responses/JobFinished'
        '500':
          $ref: '#/components/responses/InternalError'
components:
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
        request was refused before routing for a `Transfer-Encoding` header or a non-numeric
        `Content-Length` (Problem).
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
            detail: "the document: not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 6: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal (got byte 6)"
            instance: /api/v1/ik
            errors:
              - pointer: ''
                value: byte 6
                reason: "not valid JSON: [json.exception.parse_error.101] parse error at line 1, column 6: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"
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
      type: object
      required: [reachable]
      properties:
        reachable:
          type: boolean
        q_mm:
          $ref: '#/components/schemas/JointVectorMm'
          description: The joint travels (mm); only when reachable.
        failure:
          $ref: '#/components/schemas/IkFailure'
          description: Only when not reachable.
        conditioning:
          $ref: '#/components/schemas/Conditioning'
          description: Only when reachable and `include_conditioning` was true.
      oneOf:
        - properties:
            reachable: {const: true}
          required: [q_mm]
          not: {required: [failure]}
        - properties:
            reachable: {const: false}
          required: [failure]
          not:
            anyOf:
              - required: [q_mm]
              - required: [conditioning]
    IkFailure:
      description: The first leg (0-based) that fails, and by how much.
      type: object
      required: [kind, leg, message]
      properties:
        kind:
          type: string
          enum: [unreachable, stroke_limit]
          description: 'unreachable: the bar cannot reach the pose; stroke_limit: the travel is outside the stroke.'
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
          description: Only for unreachable, the negative discriminant (s·a)² − |a|² + L² (mm²).
        q_mm:
          type: number
          description: Only for stroke_limit, the travel the pose needs (mm).
        limit_mm:
          type: number
          description: Only for stroke_limit, the stroke limit it passes (mm).
      oneOf:
        - properties:
            kind: {const: unreachable}
          required: [discriminant_mm2]
        - properties:
            kind: {const: stroke_limit}
          required: [q_mm, limit_mm]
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
      type: object
      required: [status, iterations, residual_mm]
      properties:
        status:
          type: string
          enum: [converged, max_iterations, singular, other_branch]
          description: |
            converged: residual within 1e-12 mm on the geometry's IK branch. max_iterations: not
            within tolerance after max_iterations steps. singular: the constraint Jacobian lost
            rank or the iterate became non-finite. other_branch: converged onto the assembly mode
            the geometry's ik_branch excludes (no pose given).
        iterations:
          type: integer
          minimum: 0
          description: Newton steps taken.
        residual_mm:
          type: [number, 'null']
          minimum: 0
          description: Max over legs of | |bar vector| − L_i | at the last iterate (mm); null if it was not finite.
        pose:
          $ref: '#/components/schemas/Pose'
          description: Only when converged.
        conditioning:
          $ref: '#/components/schemas/Conditioning'
          description: Only when converged and `include_conditioning` was true.
      oneOf:
        - properties:
            status: {const: converged}
          required: [pose]
        - properties:
            status: {enum: [max_iterations, singular, other_branch]}
          not:
            anyOf:
              - required: [pose]
              - required: [conditioning]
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
          required: [bar_length, axis_position, axis_orientation, combined]
          additionalProperties:
            $ref: '#/components/schemas/PaperTable'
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
          maxItems: 64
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
    MotionStatus:
      description: |
        ok: every sample was computed. start_unreachable, goal_unreachable: IK of the start or
        goal pose failed (`failure.ik` says which leg and by how much). pose_unreachable (task
        space): IK of an intermediate sample failed. fk_failed (joint space): FK of a sample did
        not converge (`failure.fk_status`, `failure.residual_mm`).
      type: string
      enum: [ok, start_unreachable, goal_unreachable, pose_unreachable, fk_failed]
    MotionFailure:
      description: Where and why a move stopped; `ik` for the *_unreachable statuses, `fk_status` and `residual_mm` for fk_failed.
      type: object
      required: [sample]
      properties:
        sample:
          type: integer
          minimum: 0
          description: Index k of the failing sample (0 for the start, steps for the goal).
        ik:
          $ref: '#/components/schemas/IkFailure'
        fk_status:
          type: string
          enum: [max_iterations, singular, other_branch]
          description: Why Newton stopped (see FkResult.status).
        residual_mm:
          type: [number, 'null']
          minimum: 0
          description: FK residual at the last iterate (mm); null if it was not finite.
      oneOf:
        - required: [ik]
          not:
            anyOf:
              - required: [fk_status]
              - required: [residual_mm]
        - required: [fk_status, residual_mm]
          not: {required: [ik]}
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
      if:
        required: [space]
        properties:
          space: {const: task}
      then:
        properties:
          blend:
            enum: [linear, smoothstep]
    MotionResult:
      description: |
        The request echoed (`start` defaulted, poses as the service reads them), the status and,
        when not ok, `reason` and `failure`; the samples: all steps + 1 when ok, those before the
        failing sample for fk_failed and pose_unreachable, none when the start or the goal is
        unreachable (both are checked before any sample); `deviation` only when ok.
      type: object
      required: [library_version, geometry_name, space, blend, steps, start, goal, status, samples]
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
          $ref: '#/components/schemas/Pose'
        goal:
          $ref: '#/components/schemas/Pose'
        status:
          $ref: '#/components/schemas/MotionStatus'
        reason:
          type: string
          description: 'Only when not ok, e.g. "goal pose unreachable: leg 0 has discriminant -167850 mm^2 < 0 (bar too short to reach)".'
        failure:
          $ref: '#/components/schemas/MotionFailure'
          description: Only when not ok.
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
        deviation:
          $ref: '#/components/schemas/PathDeviation'
          description: Only when ok, against the start–goal segment.
      oneOf:
        - properties:
            status: {const: ok}
          required: [deviation]
          not:
            anyOf:
              - required: [reason]
              - required: [failure]
        - properties:
            status: {enum: [start_unreachable, goal_unreachable, pose_unreachable, fk_failed]}
          required: [reason, failure]
          not: {required: [deviation]}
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
      type: object
      required: [library_version, geometry_name, center, step_mm, max_radius_mm, direction, start_direction, yaw_deg,
                 blend, steps_per_leg, status, corners_mm, legs, max_deviation]
      properties:
        library_version:
          type: string
        geometry_name:
          type: string
        center:
          $ref: '#/components/schemas/Pose'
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
        status:
          type: string
          enum: [ok, start_unreachable, goal_unreachable, fk_failed]
          description: As a move's (MotionStatus); a spiral has no pose_unreachable.
        reason:
          type: string
          description: Only when not ok, prefixed "corner <k>:" (goal_unreachable) or "leg <k>:" (fk_failed).
        failed_leg:
          type: integer
          minimum: -1
          description: Only when not ok.
        failure:
          $ref: '#/components/schemas/MotionFailure'
          description: Only when not ok.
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
      oneOf:
        - properties:
            status: {const: ok}
          not:
            anyOf:
              - required: [reason]
              - required: [failure]
              - required: [failed_leg]
        - properties:
            status: {enum: [start_unreachable, goal_unreachable, fk_failed]}
          required: [reason, failure, failed_leg]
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
      if:
        required: [kind]
        properties:
          kind: {const: conditioning}
      then:
        not:
          anyOf:
            - required: [start]
            - required: [blends]
            - required: [steps]
            - required: [max_iterations]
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
          $ref: '#/components/schemas/Pose'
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
      oneOf:
        - properties:
            status: {const: ok}
            by_blend: {minProperties: 1}
          not: {required: [reason]}
        - properties:
            status: {const: start_unreachable}
            by_blend: {maxProperties: 0}
          required: [reason]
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
      not:
        anyOf:
          - required: [min, max_change]
          - required: [max, max_change]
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
      description: The objective as used (defaults filled in); `samples_per_pose` and `seed` only for monte_carlo.
      type: object
      required: [kind, horizontal_weight, vertical_weight, yaw_weight_mm_per_deg]
      properties:
        kind:
          $ref: '#/components/schemas/ObjectiveKind'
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
      oneOf:
        - properties:
            kind: {const: first_order}
          not:
            anyOf:
              - required: [samples_per_pose]
              - required: [seed]
        - properties:
            kind: {const: monte_carlo}
          required: [samples_per_pose, seed]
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
        The search with the footprint limit set to `footprint_radius_mm`. Where it found no
        feasible design, `objective_mm`, `base_radius_mm`, `monte_carlo_max_horizontal_mm` and
        `geometry` are null and `active_constraints` is empty; `monte_carlo_max_horizontal_mm` is
        also null for a feasible design that could not be studied.
      type: object
      required: [footprint_radius_mm, feasible, objective_mm, monte_carlo_max_horizontal_mm, base_radius_mm,
                 active_constraints, evaluations, geometry]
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
      enum: [studies, evaluations, maps, optimizations]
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
          description: The request's seed (its default if absent; `search.seed` for an optimization); always 0 for a map, which draws no random numbers.
    JobProgress:
      type: object
      required: [fraction, stage, best_so_far]
      properties:
        fraction:
          type: number
          minimum: 0
          maximum: 1
        stage:
          type: string
          description: 'What is being computed ("queued", "starting", "Monte Carlo study: pose 776 of 3721", "candidate 2 of 3 (name): reachability", "deviation map: point 16 of 27", "geometry search: 120 evaluations", "done", ...).'
        best_so_far:
          description: |
            Evaluations: the best candidate evaluated so far; optimizations: the search's best so
            far (OptimizationBestSoFar); null otherwise, before there is one, and once the job has
            succeeded.
          oneOf:
            - type: 'null'
            - type: object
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
            - $ref: '#/components/schemas/OptimizationBestSoFar'
    JobError:
      description: A failed job's problem (as Problem but without instance); 422 with errors for refused input, or 500.
      type: object
      required: [type, title, status, detail]
      properties:
        type:
          type: string
          enum: [/problems/invalid-input, /problems/internal-error]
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
      type: object
      required: [id, kind, state, location, created_at, updated_at, input_hash, seed, library_version, request]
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
        progress:
          $ref: '#/components/schemas/JobProgress'
          description: While queued or running, and when succeeded (fraction 1, stage "done").
        result:
          description: Only when succeeded.
          oneOf:
            - $ref: '#/components/schemas/StudyResult'
            - $ref: '#/components/schemas/EvaluationResult'
            - $ref: '#/components/schemas/DeviationMapResult'
            - $ref: '#/components/schemas/ConditioningMapResult'
            - $ref: '#/components/schemas/OptimizationResult'
        error:
          $ref: '#/components/schemas/JobError'
          description: Only when failed.
        detail:
          type: string
          description: Only when interrupted, says to resubmit.
        request:
          description: |
            The request as submitted (re-serialised, keys sorted). anyOf, not oneOf: a study
            request with only `preset` (or `geometry`), `tolerances` and `workspace` is also a
            valid optimization request; the per-kind status schemas pin the request's schema.
          anyOf:
            - $ref: '#/components/schemas/StudyRequest'
            - $ref: '#/components/schemas/EvaluationRequest'
            - $ref: '#/components/schemas/MapRequest'
            - $ref: '#/components/schemas/OptimizationRequest'
    StudyJobStatus:
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          properties:
            kind:
              const: studies
            result:
              $ref: '#/components/schemas/StudyResult'
            request:
              $ref: '#/components/schemas/StudyRequest'
    EvaluationJobStatus:
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          properties:
            kind:
              const: evaluations
            result:
              $ref: '#/components/schemas/EvaluationResult'
            request:
              $ref: '#/components/schemas/EvaluationRequest'
    MapJobStatus:
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          properties:
            kind:
              const: maps
            result:
              oneOf:
                - $ref: '#/components/schemas/DeviationMapResult'
                - $ref: '#/components/schemas/ConditioningMapResult'
            request:
              $ref: '#/components/schemas/MapRequest'
    OptimizationJobStatus:
      allOf:
        - $ref: '#/components/schemas/JobStatus'
        - type: object
          properties:
            kind:
              const: optimizations
            progress:
              type: object
              properties:
                best_so_far:
                  oneOf:
                    - type: 'null'
                    - $ref: '#/components/schemas/OptimizationBestSoFar'
            result:
              $ref: '#/components/schemas/OptimizationResult'
            request:
              $ref: '#/components/schemas/OptimizationRequest'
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
