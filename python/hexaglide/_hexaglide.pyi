# Type stubs of the extension module hexaglide._hexaglide (pybind11; python/src/*.cpp).
# Units: lengths mm, angles degrees unless a name says rad. Frames: base B, platform P;
# R_BP = Rz(rz)·Ry(ry)·Rx(rx). "(n, 6)" arrays become "(6,)" (and "(n,)" scalars) for one pose.
from typing import Any, Callable, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
STUDY_SOURCES: Tuple[str, str, str, str]

ArrayLike = npt.ArrayLike
F64 = npt.NDArray[np.float64]

class InvalidInput(ValueError):
    """Bad input: `pointer` (JSON pointer or argument/index), `value` (text), `reason`."""
    pointer: Optional[str]
    value: Optional[str]
    reason: Optional[str]

class Geometry:
    """An immutable, validated Hexaglide geometry."""
    @staticmethod
    def preset(name: str = "paper-prototype") -> Geometry: ...
    @classmethod
    def from_json(cls, document: Any) -> Geometry:
        """From the geometry JSON form: text or dict."""
    @staticmethod
    def from_file(path: Any) -> Geometry: ...
    @staticmethod
    def from_parameters(base: Optional[Geometry] = None, *, name: Optional[str] = None,
                        ik_branch: Optional[str] = None,
                        home_position_mm: Optional[ArrayLike] = None,
                        home_rotation_deg: Optional[ArrayLike] = None,
                        base_anchors_mm: Optional[ArrayLike] = None, axes: Optional[ArrayLike] = None,
                        platform_joints_mm: Optional[ArrayLike] = None,
                        bar_length_mm: Optional[ArrayLike] = None,
                        stroke_mm: Optional[ArrayLike] = None) -> Geometry: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...
    @property
    def name(self) -> str: ...
    @property
    def ik_branch(self) -> str: ...
    @property
    def base_anchors_B_mm(self) -> F64:
        """(6, 3) S_i in B, mm."""
    @property
    def axes_B(self) -> F64:
        """(6, 3) unit axis directions s_i in B."""
    @property
    def platform_joints_P_mm(self) -> F64:
        """(6, 3) P_i in P, mm."""
    @property
    def bar_lengths_mm(self) -> F64:
        """(6,) L_i, mm."""
    @property
    def strokes_mm(self) -> F64:
        """(6, 2) [min, max] joint travel, mm."""
    @property
    def home_mm_deg(self) -> F64:
        """(6,) home pose: x, y, z mm in B; rx, ry, rz deg."""
    @property
    def home_joints_mm(self) -> F64:
        """(6,) joint travel at home, mm."""

def parameter_names() -> list[str]:
    """The 60 columns of J_x_params ('leg1.bar_length_mm', ...)."""

class IkBatch:
    status_names: Tuple[str, str, str, str]  # ('ok', 'unreachable', 'stroke_limit', 'not_computed')
    cancelled: bool                      # the progress callback (or Ctrl-C) stopped the batch
    q_mm: F64                            # (n, 6) mm; NaN where not ok
    ok: npt.NDArray[np.bool_]            # (n,)
    status: npt.NDArray[np.int8]         # (n,) index into status_names
    failure_leg: npt.NDArray[np.int32]   # (n,) 0-based, -1 if ok
    discriminant_mm2: F64                # (n,) unreachable legs' negative discriminant, mm²
    failure_q_mm: F64                    # (n,) joint travel beyond a stroke limit, mm
    limit_mm: F64                        # (n,) that limit, mm
    def __len__(self) -> int: ...
    def describe(self, index: int) -> str: ...
    def to_json(self) -> str:
        """{'results': [...]} as POST /api/v1/ik."""

class FkBatch:
    status_names: Tuple[str, str, str, str, str]  # (... 'other_branch', 'not_computed')
    cancelled: bool
    poses_mm_deg: F64                        # (n, 6) x, y, z mm in B; rx, ry, rz deg; NaN unless converged
    converged: npt.NDArray[np.bool_]
    status: npt.NDArray[np.int8]
    iterations: npt.NDArray[np.int32]
    residual_mm: F64
    def __len__(self) -> int: ...
    def to_json(self) -> str:
        """{'results': [...]} as POST /api/v1/fk."""

Progress = Optional[Callable[[int, int], Optional[bool]]]

def ik(geometry: Geometry, poses_mm_deg: ArrayLike, check_stroke: bool = True,
       progress: Progress = None) -> IkBatch:
    """Closed-form IK of (n, 6) poses (x, y, z mm of the platform origin in B; rx, ry, rz deg).

    progress(rows_done, rows_total) every 4096 rows; False cancels (IkBatch.cancelled)."""
def fk(geometry: Geometry, joints_mm: ArrayLike, initial_pose_mm_deg: Optional[ArrayLike] = None,
       max_iterations: Optional[int] = None, progress: Progress = None) -> FkBatch:
    """Newton FK of (n, 6) joint travels (mm). progress as in ik."""
def jacobian_q_x(geometry: Geometry, poses_mm_deg: ArrayLike) -> F64:
    """(n, 6, 6): q̇ (mm/s) = J_q_x·[v_B (mm/s); ω_B (rad/s)]; NaN where unreachable."""
def jacobian_x_params(geometry: Geometry, poses_mm_deg: ArrayLike) -> F64:
    """(n, 6, 60): pose change (x, y, z mm; rx, ry, rz rad) per parameter (parameter_names())."""
def conditioning(geometry: Geometry, poses_mm_deg: ArrayLike) -> dict[str, F64]:
    """'condition_number', 'horizontal_amplification' (mm/mm), 'translational_gain' (mm/mm)."""

class StudyResult:
    grid_shape: Tuple[int, int, int]          # (nx, ny, nz), x fastest
    nominal_poses_mm_deg: F64                 # (n, 6)
    max_abs_deviation_mm_deg: F64             # (n, 6) per pose, max over samples of |deviation|
    worst_sample_deviation_mm_deg: F64        # (n, 6) signed
    worst_sample: npt.NDArray[np.int32]
    failed_samples: npt.NDArray[np.int32]
    statistics: dict[str, dict[str, float]]   # {'dx_mm': {'max', 'mean', 's'}, ..., 'rz_deg': ...}
    total_failed_samples: int
    cancelled: bool                           # Monte Carlo or first-order part stopped by progress
    wall_s: float
    samples_per_pose: int
    seed: int
    first_order_worst_case_mm_deg: Optional[F64]
    first_order_rms_mm_deg: Optional[F64]
    worst_case_horizontal_mm: Optional[F64]
    horizontal_amplification: Optional[F64]
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...

def paper_table(source: str) -> dict:
    """The published Table 3-6 of a source: {'title', 'dx_mm': {'max', 'mean', 's'}, ...}."""
def paper_tolerances(source: str) -> dict[str, float]: ...
def _study(request_text: str, first_order: bool, progress: Optional[Callable[[int, int], Any]]) -> StudyResult: ...
def _paper_study_request(geometry: Geometry, source: str) -> str: ...

class OptimizationResult:
    status: str          # 'optimized' | 'infeasible' | 'cancelled'
    stop_reason: str     # 'completed' | 'evaluation_budget' | 'time_limit' | 'cancelled'
    message: str
    evaluations: int
    wall_s: float
    worst_violation: float
    worst_constraint: str
    start_geometry: Geometry
    optimum_geometry: Optional[Geometry]
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...

def _optimize(request_text: str, progress: Optional[Callable[[int, float, bool], Any]]) -> OptimizationResult: ...

class Recording:
    @staticmethod
    def from_csv(text: str) -> Recording: ...
    def to_csv(self, comment: str = "") -> str: ...
    def __len__(self) -> int: ...
    q_mm: F64                      # (n, 6) commanded joint travel, mm
    measured_pose_mm_deg: F64      # (n, 6) x, y, z mm in B; rx, ry, rz deg; NaN where not measured
    time_s: Optional[F64]
    covariates: dict[str, F64]

class Diagnosis:
    stops: int
    training_stops: int
    heldout_stops: int
    cancelled: bool
    predicted_accuracy_mm: float
    heldout_rms_mm: dict[str, float]   # 'nominal', 'geometry', 'final'
    findings: list[dict]
    calibrated_geometry: Geometry
    def position_residual_mm(self, stage: str = "baseline") -> F64:
        """(n, 3) measured − predicted position, mm in B; stage 'baseline' | 'geometry' | 'final'."""
    def joint_residual_mm(self, stage: str = "baseline") -> F64: ...
    def to_json(self, include_per_stop: bool = True) -> str: ...
    def to_dict(self, include_per_stop: bool = True) -> dict: ...
    def calibrated_model_json(self) -> str: ...

def _diagnose(recording: Recording, geometry: Geometry, heldout_fraction: Optional[float],
              screw_lead_mm: Optional[float], threads: int,
              progress: Optional[Callable[[float, str], Any]]) -> Diagnosis: ...

class Synthesis:
    recording: Recording
    cancelled: bool                # progress returned False: the recording holds the stops done
    def machine(self) -> SimulatedMachine:
        """The simulated real machine (backlash, lead errors, drift per hour; not compliance)."""
    real_geometry: Geometry
    def to_csv(self) -> str: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...

def _synth(geometry: Geometry, effects: Sequence[Tuple[str, Sequence[int], float]], geometric_errors: str,
           joint_zero_tolerance_mm: float, seed: int, stops: int, pattern: str, noise_mm: Optional[float],
           rotation_noise_deg: Optional[float], record_rotation: bool, record_temperature: bool,
           record_load: bool, screw_lead_mm: Optional[float],
           progress: Optional[Callable[[int, int], Any]]) -> Synthesis: ...
def _assemble(body_text: str) -> Tuple[str, str, Recording]: ...

# ---- commissioning (python/src/commissioning_bindings.cpp) -----------------------------------------

class CalibrationPlan:
    """A D-optimal calibration plan; program arrays have one row per stop in execution order."""
    measured_stops: int
    reference_stops: int
    candidate_count: int
    identifiable_geometric: int          # of the 60 geometric parameters' directions
    predicted_accuracy_mm: float         # RMS per coordinate after calibration, mm
    target_reached: bool
    smallest_stops_for_target: int
    effects: list[str]
    indices: dict[str, float]            # product_index_O1, condition_number, min_singular_value, ...
    accuracy_curve_mm: F64               # predicted accuracy of N = first_curve_stops, ..., mm
    first_curve_stops: int
    program_q_mm: F64                    # (n, 6) commanded joint travel, mm
    program_targets_mm_deg: F64          # (n, 6) target poses: x, y, z mm in B; rx, ry, rz deg
    program_direction: F64               # (n, 6) ±1: each joint's direction into the stop
    program_t_s: F64                     # (n,) planned time since the start, s
    program_reference: npt.NDArray[np.bool_]  # (n,) a reference stop at home
    parameters: list[dict]               # [{'leg' (1-based), 'parameter', 'sigma'}]
    def to_json(self) -> str:
        """As `hexaglide plan --json`."""
    def to_dict(self) -> dict: ...
    def program_csv(self) -> str:
        """As `hexaglide plan --out FILE` writes it."""

def _plan(request_text: str) -> CalibrationPlan: ...

class PlanPrediction:
    """The prediction for a given program (predict_plan)."""
    indices: dict[str, float]
    predicted_accuracy_mm: float         # RMS per coordinate over the plan's candidates, mm
    identifiable_geometric: int
    parameters: list[dict]               # [{'leg' (1-based), 'parameter', 'sigma'}]

def _predict_plan(request_text: str, targets: ArrayLike, reference: Optional[Sequence[bool]]) -> PlanPrediction: ...

class Registration:
    """A tracker registered to the machine: X_BT (p_B = R_BT·m_T + p_BT), reflectors in P, geometry."""
    tracker_to_base_mm_deg: F64          # (6,) p_BT mm in B, R_BT as rx, ry, rz deg
    tracker_to_base_sigma: F64           # (6,) 1σ: mm, deg about B's axes
    reflectors_P_mm: F64                 # (k, 3) in P, mm
    reflectors_sigma_mm: F64             # (k, 3) mm
    geometry_delta: F64                  # (60,) parameter_names() columns; mm, rad
    identifiable_count: int
    unidentifiable_count: int
    residual_sigma_mm: float
    inlier_rms_mm: float
    measurements: int
    iterations: int
    converged: bool
    rejected: list[dict]                 # [{'stop', 'reflector' (1-based), 'line', 'residual_mm'}]
    recording: Recording                 # the base-frame recording for diagnose()
    def to_json(self) -> str:
        """As `hexaglide register --json`."""
    def to_dict(self) -> dict: ...

def _register(request_text: str) -> Registration: ...

class Compensation:
    """Corrected joint commands (mm) for poses visited in order, and controller tables/exports."""
    targets_mm_deg: F64                  # (n, 6)
    nominal_q_mm: F64                    # (n, 6) nominal IK, mm
    q_mm: F64                            # (n, 6) corrected commands, mm
    direction: F64                       # (n, 6) ±1
    ok: npt.NDArray[np.bool_]            # (n,)
    errors: list[Optional[str]]
    formats: list[str]
    table_nominal_mm: F64                # (6, rows) ascending, mm
    table_forward_trim_mm: F64           # (6, rows) mm, travelling towards +q
    table_reverse_trim_mm: F64           # (6, rows) mm, travelling towards −q
    table_interpolation_error_mm: F64    # (6,) mm
    joint_zero_offset_mm: F64            # (6,) mm
    calibrated_geometry: Geometry
    pose_dependent: list[str]
    files: dict[str, str]                # {file name: text} of the formats asked
    def to_json(self) -> str:
        """As `hexaglide compensate ... --json`: {'commands'?, 'export'?}."""
    def to_dict(self) -> dict: ...
    def commands_csv(self) -> str: ...

def _compensate(request_text: str, poses: Optional[ArrayLike], with_export: bool) -> Compensation: ...
def export_formats() -> list[dict[str, str]]:
    """[{'name', 'description', 'manual_section'}] of the controller export formats."""

# ---- motion (python/src/motion_bindings.cpp) -------------------------------------------------------

class Move:
    """One sampled move; per-sample arrays (computed on access). Poses: x, y, z mm in B; rx, ry, rz deg."""
    status: str                          # 'ok' | 'start_unreachable' | 'goal_unreachable' | 'pose_unreachable' | 'fk_failed'
    ok: bool
    reason: Optional[str]
    time_fraction: F64                   # (n,)
    q_mm: F64                            # (n, 6) mm
    poses_mm_deg: F64                    # (n, 6)
    fk_iterations: npt.NDArray[np.int32]
    deviation_mm: F64                    # (n, 3) from the straight start-goal segment, mm in B
    deviation: Optional[dict]            # max_mm, vector_mm, sample, time_fraction, ...
    def to_json(self) -> str:
        """As `hexaglide motion --request FILE --json` (without 'wall_ms')."""
    def to_dict(self) -> dict: ...

def _move(request_text: str) -> Move: ...

class Spiral:
    status: str
    ok: bool
    reason: Optional[str]
    failed_leg: int
    corners_mm: F64                      # (m, 3) in B, mm, the center first
    leg_max_deviation_mm: F64            # (legs,) mm
    worst_leg: int
    worst: Optional[dict]
    samples: dict[str, Any]              # 'leg', 'time_fraction', 'q_mm', 'poses_mm_deg', 'fk_iterations'
    def to_json(self) -> str:
        """As `hexaglide spiral --request FILE --json` (without 'wall_ms')."""
    def to_dict(self) -> dict: ...

def _spiral(request_text: str) -> Spiral: ...

class DeviationMap:
    status: str                          # 'ok' | 'start_unreachable' | 'cancelled'
    cancelled: bool
    grid_shape: Tuple[int, int, int]     # (nx, ny, nz), x fastest
    goals_mm_deg: F64                    # (n, 6)
    blends: list[str]
    ok: npt.NDArray[np.bool_]            # (blends, n)
    summaries: dict[str, dict]
    def field(self, name: str = "max_mm") -> F64:
        """(blends, n) ((blends, n, 3) for 'vector_mm'), mm / deg; NaN where the move failed."""
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...

class ConditioningMap:
    status: str                          # 'ok' | 'cancelled'
    cancelled: bool
    grid_shape: Tuple[int, int, int]
    poses_mm_deg: F64                    # (n, 6)
    reachable: npt.NDArray[np.bool_]     # (n,)
    reachable_points: int
    global_conditioning_index: float
    fields: dict[str, F64]               # condition_number, manipulability, ... (n,) NaN where unreachable
    statistics: dict[str, dict]
    def to_json(self) -> str: ...
    def to_dict(self) -> dict: ...

def _map(request_text: str, progress: Optional[Callable[[int, int], Any]]) -> Any: ...

# ---- design checks (python/src/check_bindings.cpp) -------------------------------------------------

class CheckResult:
    passed: bool                         # every candidate passes every limit (CLI exit code 0)
    cancelled: bool
    candidates: list[dict]               # as to_json()'s 'candidates'
    def to_json(self) -> str:
        """As `hexaglide check --json`."""
    def to_dict(self) -> dict: ...
    def markdown(self) -> str: ...
    def text(self) -> str: ...
    def junit_xml(self) -> str: ...

def _check(budget_text: str, candidates: Sequence[Tuple[str, Geometry]], model_text: Optional[str],
           model_source: str, recording: Optional[Recording], recording_source: str,
           progress: Optional[Callable[[int, int, float, str], Any]]) -> CheckResult: ...

class SimulatedMachine:
    """The real machine behind a Synthesis (Synthesis.machine()), running any motor commands."""
    geometry: Geometry
    def run(self, motor_commands_mm: ArrayLike, seed: int = 1, record_rotation: bool = True) -> Recording:
        """(n, 6) motor commands (mm) run in order from home and measured: a Recording."""
