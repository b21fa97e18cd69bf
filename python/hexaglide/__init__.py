"""Hexaglide parallel manipulators from Python: the C++ library with NumPy arrays in and out.

Frames: the base frame B (fixed, z up) and the platform frame P. A pose is the platform origin in
B and R_BP = Rz(rz)·Ry(ry)·Rx(rx); pose arrays are ``(n, 6)``: x, y, z in mm, rx, ry, rz in
degrees (``*_mm_deg``). Joint arrays are ``(n, 6)`` joint travels in mm (``joints_mm``).

Everything numeric happens in the C++ core (the same calls as the ``hexaglide`` CLI and the HTTP
service); requests are read by the library's JSON readers, so a bad field raises
:class:`InvalidInput` with the same JSON pointer, value and reason as the CLI and the API. Long
calls release the GIL; ``progress`` callbacks may return ``False`` to cancel (Ctrl-C cancels too).

    >>> import hexaglide as hg
    >>> g = hg.Geometry.preset("paper-prototype")
    >>> q = hg.ik(g, [[0, 0, 278.256, 0, 0, 0], [5, 0, 280, 0, 0, 1]]).q_mm        # (2, 6) mm
    >>> hg.fk(g, q).poses_mm_deg                                                  # (2, 6)
    >>> r = hg.paper_study("bar_length"); r.statistics["dx_mm"]                   # Table 3
"""
from __future__ import annotations

import json as _json
import os as _os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as _np

from ._hexaglide import (  # noqa: F401  (re-exported)
    STUDY_SOURCES,
    CalibrationPlan,
    CheckResult,
    Compensation,
    ConditioningMap,
    DeviationMap,
    Diagnosis,
    FkBatch,
    Geometry,
    IkBatch,
    InvalidInput,
    Move,
    OptimizationResult,
    PlanPrediction,
    Recording,
    Registration,
    SimulatedMachine,
    Spiral,
    StudyResult,
    Synthesis,
    __version__,
    conditioning,
    export_formats,
    fk,
    ik,
    jacobian_q_x,
    jacobian_x_params,
    paper_table,
    paper_tolerances,
    parameter_names,
)
from . import _hexaglide

__all__ = [
    "Assembly", "CalibrationPlan", "CheckResult", "Compensation", "ConditioningMap",
    "DeviationMap", "Diagnosis", "FkBatch", "Geometry", "IkBatch", "InvalidInput", "Move",
    "OptimizationResult", "PlanPrediction", "Recording", "Registration", "STUDY_SOURCES",
    "SimulatedMachine", "Spiral", "StudyResult", "Synthesis", "as_grid", "assemble", "check",
    "compensate", "conditioning", "conditioning_map", "deviation_map", "diagnose",
    "export_formats", "fk", "ik", "jacobian_q_x", "jacobian_x_params", "move", "optimize",
    "paper_study", "paper_table", "paper_tolerances", "parameter_names", "plan", "predict_plan",
    "read_recording", "register", "spiral", "study", "synth",
]

PathLike = Union[str, "_os.PathLike[str]"]
Request = Union[Mapping[str, Any], str, None]


def _invalid(pointer: str, value: str, reason: str) -> InvalidInput:
    """An InvalidInput raised by this shell (argument shapes), with the core's attributes."""
    error = InvalidInput(f"{pointer}: {reason} (got {value})")
    error.pointer, error.value, error.reason = pointer, value, reason
    return error


def _to_plain(value: Any) -> Any:
    """NumPy arrays and scalars inside a request as JSON-ready lists and numbers."""
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, _np.generic):
        return value.item()
    if isinstance(value, Geometry):
        return value.to_dict()
    raise TypeError(f"{type(value).__name__} is not JSON serializable")


def _request_text(request: Request, request_file: Optional[PathLike], fields: Mapping[str, Any]) -> str:
    """A request (dict, JSON text or file) with `fields` set on top, as JSON text."""
    if request is not None and request_file is not None:
        raise TypeError("give request or request_file, not both")
    if request_file is not None:
        with open(request_file, encoding="utf-8") as f:
            request = f.read()
    if isinstance(request, str):
        document: Any = _json.loads(request)
        if not isinstance(document, dict):
            # Left to the reader, which names what it expected.
            return request
    else:
        document = dict(request or {})
    for key, value in fields.items():
        if value is not None:
            document[key] = value
    return _json.dumps(document, default=_to_plain)


def _geometry_fields(geometry: Optional[Geometry], preset: Optional[str]) -> dict:
    if geometry is not None and preset is not None:
        raise TypeError("give geometry or preset, not both")
    if geometry is not None:
        return {"geometry": geometry.to_dict()}
    if preset is not None:
        return {"preset": preset}
    return {}


def _from_file(path: PathLike) -> Geometry:
    """A geometry from a JSON file (the geometry JSON form, as `hexaglide geometry` prints)."""
    with open(path, encoding="utf-8") as f:
        return Geometry.from_json(f.read())


def _from_parameters(base: Optional[Geometry] = None, *, name: Optional[str] = None,
                     ik_branch: Optional[str] = None,
                     home_position_mm: Optional[Sequence[float]] = None,
                     home_rotation_deg: Optional[Sequence[float]] = None,
                     base_anchors_mm: Any = None, axes: Any = None, platform_joints_mm: Any = None,
                     bar_length_mm: Any = None, stroke_mm: Any = None) -> Geometry:
    """A geometry from keyword arguments, the others taken from `base` (default: the paper prototype).

    base_anchors_mm: (6, 3) S_i in the base frame B, mm. axes: (6, 3) unit axis directions in B.
    platform_joints_mm: (6, 3) P_i in the platform frame P, mm. bar_length_mm: one length or six,
    mm. stroke_mm: [min, max] for every leg or (6, 2), mm. home_position_mm: (3,) platform origin
    in B, mm; home_rotation_deg: (3,) rx, ry, rz, degrees. ik_branch: 'platform_above_joints' or
    'platform_below_joints'. Validated by the core; InvalidInput names the field as in the JSON
    form, e.g. '/legs/2/bar_length_mm'.
    """
    document = (base or Geometry.preset("paper-prototype")).to_dict()
    if name is not None:
        document["name"] = name
    if ik_branch is not None:
        document["ik_branch"] = ik_branch
    if home_position_mm is not None:
        document["home"]["position_mm"] = _np.asarray(home_position_mm, dtype=float).tolist()
    if home_rotation_deg is not None:
        document["home"]["rotation_deg"] = _np.asarray(home_rotation_deg, dtype=float).tolist()
    legs = document["legs"]

    def per_leg(key: str, value: Any, width: int) -> None:
        if value is None:
            return
        a = _np.asarray(value, dtype=float)
        if width == 0:  # scalar per leg
            a = _np.broadcast_to(a, (6,)) if a.ndim == 0 else a
        elif a.ndim == 1:
            a = _np.broadcast_to(a, (6, width))
        if a.shape[0] != 6:
            raise _invalid(key, f"shape {a.shape}", "expected one value per leg (6)")
        for leg, v in zip(legs, a.tolist()):
            leg[key] = v

    per_leg("base_anchor_mm", base_anchors_mm, 3)
    per_leg("axis", axes, 3)
    per_leg("platform_joint_mm", platform_joints_mm, 3)
    per_leg("bar_length_mm", bar_length_mm, 0)
    per_leg("stroke_mm", stroke_mm, 2)
    return Geometry.from_json(_json.dumps(document))


def _from_json(cls, document: Union[str, Mapping[str, Any]]) -> Geometry:  # noqa: ANN001
    """A geometry from its JSON form (text or dict; include/hexaglide/io/geometry_json.hpp).

    Validated by the core; InvalidInput names the JSON pointer, e.g. '/legs/2/bar_length_mm'.
    """
    text = document if isinstance(document, str) else _json.dumps(document, default=_to_plain)
    return _geometry_from_json_text(text)


_geometry_from_json_text = Geometry.from_json
Geometry.from_json = classmethod(_from_json)  # type: ignore[method-assign]
Geometry.from_file = staticmethod(_from_file)  # type: ignore[attr-defined]
Geometry.from_parameters = staticmethod(_from_parameters)  # type: ignore[attr-defined]


def study(request: Request = None, *, request_file: Optional[PathLike] = None,
          geometry: Optional[Geometry] = None, preset: Optional[str] = None,
          tolerances: Optional[Mapping[str, float]] = None,
          grid: Optional[Mapping[str, Any]] = None, poses_mm_deg: Any = None,
          samples_per_pose: Optional[int] = None, seed: Optional[int] = None,
          z_reference: Optional[str] = None, threads: Optional[int] = None,
          first_order: bool = True,
          progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> StudyResult:
    """A Monte Carlo tolerance study (the seed paper's method) and its first-order bounds.

    The request is the study request JSON form (include/hexaglide/io/study_json.hpp; as
    `hexaglide study --request FILE`): a dict, JSON text or `request_file`, with keyword
    arguments set on top of it. tolerances: {'bar_length_mm', 'axis_position_mm',
    'axis_orientation_arcmin', 'platform_joint_mm', 'joint_zero_offset_mm'} half-widths.
    The workspace: grid={'x_mm': {'min', 'max', 'step'}, 'y_mm': ..., 'z_mm': ...,
    'rotation_deg': [rx, ry, rz]} or poses_mm_deg=(n, 6) array (x, y, z mm in B; rx, ry, rz deg).
    samples_per_pose (1..1e6, default 100), seed (default 1), z_reference 'nominal' or
    'first_sample' (the authors' notebook), threads (0: all cores; results do not depend on it).
    progress(poses_done, poses_total) may return False to cancel (result.cancelled).
    Raises InvalidInput naming the field ('/tolerances/bar_length_mm', '/workspace/poses/3').
    """
    workspace = None
    if grid is not None and poses_mm_deg is not None:
        raise TypeError("give grid or poses_mm_deg, not both")
    if grid is not None:
        workspace = {"grid": grid}
    if poses_mm_deg is not None:
        p = _np.atleast_2d(_np.asarray(poses_mm_deg, dtype=float))
        if p.ndim != 2 or p.shape[1] != 6:
            raise _invalid("poses_mm_deg", f"shape {p.shape}", "expected shape (n, 6)")
        workspace = {"poses": [{"position_mm": row[:3], "rotation_deg": row[3:]} for row in p.tolist()]}
    fields = dict(_geometry_fields(geometry, preset), tolerances=tolerances, workspace=workspace,
                  samples_per_pose=samples_per_pose, seed=seed, z_reference=z_reference, threads=threads)
    return _hexaglide._study(_request_text(request, request_file, fields), first_order, progress)


def paper_study(source: str = "combined", *, geometry: Optional[Geometry] = None,
                samples_per_pose: int = 100, seed: int = 1, z_reference: str = "nominal",
                threads: int = 0, first_order: bool = True,
                progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> StudyResult:
    """The paper's study for one source, as `hexaglide study --source SOURCE`.

    source: 'bar_length' (Table 3), 'axis_position' (4), 'axis_orientation' (5), 'combined' (6).
    The 13 x 13 grid (x, y in -30..30 mm, step 5) at the geometry's home height, zero rotation;
    the source's ISO 2768-f tolerances. Compare with paper_table(source).
    """
    base = _json.loads(_hexaglide._paper_study_request(geometry or Geometry.preset("paper-prototype"), source))
    base.update(samples_per_pose=samples_per_pose, seed=seed, z_reference=z_reference, threads=threads)
    return _hexaglide._study(_json.dumps(base), first_order, progress)


def as_grid(result: Any, field: Any) -> _np.ndarray:
    """A per-pose array of a grid study or map reshaped to (nz, ny, nx, ...) (x fastest); a view, no copy.

    result: a StudyResult, DeviationMap or ConditioningMap (anything with grid_shape). For a
    DeviationMap field of shape (blends, n, ...) the result is (blends, nz, ny, nx, ...).
    """
    a = _np.asarray(field)
    nx, ny, nz = result.grid_shape
    if isinstance(result, DeviationMap) and a.ndim >= 2 and a.shape[1] == nx * ny * nz:
        return a.reshape((a.shape[0], nz, ny, nx) + a.shape[2:])
    return a.reshape((nz, ny, nx) + a.shape[1:])


def optimize(request: Request = None, *, request_file: Optional[PathLike] = None,
             geometry: Optional[Geometry] = None, preset: Optional[str] = None,
             progress: Optional[Callable[[int, float, bool], Optional[bool]]] = None,
             **fields: Any) -> OptimizationResult:
    """Geometry optimization (NLopt): the design with the least worst-case pose error.

    The request is the optimization request JSON form (include/hexaglide/io/optimizer_json.hpp;
    as `hexaglide optimize --request FILE`): a dict, JSON text or `request_file`; keyword
    arguments (design_space=, tolerances=, workspace=, objective=, constraints=, search=, study=,
    pareto=) replace those fields. Without a geometry the paper prototype is the start.
    progress(evaluations, best_objective_mm, feasible_found) may return False to cancel.
    Raises InvalidInput naming the field ('/search/starts').
    """
    merged = dict(_geometry_fields(geometry, preset), **fields)
    text = _request_text(request, request_file, merged)
    document = _json.loads(text)
    if isinstance(document, dict) and "geometry" not in document and "preset" not in document:
        document["preset"] = "paper-prototype"
        text = _json.dumps(document)
    return _hexaglide._optimize(text, progress)


def read_recording(path: PathLike) -> Recording:
    """A recording from a CSV file (../shared/formats/recording.md); InvalidInput names line and column."""
    with open(path, encoding="utf-8") as f:
        return Recording.from_csv(f.read())


def diagnose(recording: Union[Recording, PathLike], geometry: Optional[Geometry] = None, *,
             heldout_fraction: Optional[float] = None, screw_lead_mm: Optional[float] = None,
             threads: int = 1,
             progress: Optional[Callable[[float, str], Optional[bool]]] = None) -> Diagnosis:
    """A recording against the simulation, as `hexaglide diagnose --recording FILE --json`.

    recording: a Recording or the path of a CSV file. geometry: the nominal geometry (default:
    the paper prototype). heldout_fraction: the last fraction of stops held out (default 0.3);
    screw_lead_mm: the lead lead_periodic repeats with (default 10); threads (default 1; 0: all
    cores; results do not depend on it). progress(fraction_done, stage) may return False to cancel.
    """
    if not isinstance(recording, Recording):
        recording = read_recording(recording)
    return _hexaglide._diagnose(recording, geometry or Geometry.preset("paper-prototype"),
                                heldout_fraction, screw_lead_mm, threads, progress)


def synth(effect: Optional[str] = None, legs: Sequence[int] = (), size: Optional[float] = None, *,
          effects: Sequence[tuple] = (), geometry: Optional[Geometry] = None, seed: int = 1,
          stops: int = 1000, pattern: str = "random_stops",
          geometric_errors: Union[str, Mapping[str, float]] = "iso2768-f",
          joint_zero_tolerance_mm: float = 0.0, noise_mm: Optional[float] = None,
          rotation_noise_deg: Optional[float] = None, record_rotation: bool = True,
          record_temperature: bool = True, record_load: bool = True,
          screw_lead_mm: Optional[float] = None,
          progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> Synthesis:
    """A synthetic recording of a machine with hidden geometric errors and effects (`hexaglide synth`).

    effect, legs (1-based), size: one hidden effect (backlash: dead band, mm; lead_scale: mm/mm;
    lead_periodic: amplitude, mm; thermal_growth: mm per K; compliance: mm per N), or effects=
    [(effect, legs, size), ...]. geometric_errors: 'iso2768-f' (the default), 'none' or a
    tolerances dict; joint_zero_tolerance_mm adds joint-zero errors. noise_mm (default 0.005 per
    coordinate), rotation_noise_deg (default 0.00286). The same seed gives the same recording.
    progress(stops_done, stops_total), called about 200 times, may return False to cancel
    (result.cancelled; the recording then holds the stops done).
    """
    all_effects = [tuple(e) for e in effects]
    if effect is not None:
        if size is None or not legs:
            raise TypeError("an effect needs legs and size")
        all_effects.append((effect, list(legs), float(size)))
    errors = geometric_errors if isinstance(geometric_errors, str) else _json.dumps(dict(geometric_errors))
    return _hexaglide._synth(geometry or Geometry.preset("paper-prototype"),
                             [(str(e), [int(x) for x in l], float(s)) for e, l, s in all_effects],
                             errors, joint_zero_tolerance_mm, seed, stops, pattern, noise_mm,
                             rotation_noise_deg, record_rotation, record_temperature, record_load,
                             screw_lead_mm, progress)


# ---- motion ---------------------------------------------------------------------------------------

def _with_geometry(text: str) -> str:
    """A request without 'geometry' and 'preset' gets the paper prototype (as the CLI's default)."""
    document = _json.loads(text)
    if isinstance(document, dict) and "geometry" not in document and "preset" not in document:
        document["preset"] = "paper-prototype"
        return _json.dumps(document)
    return text


def _pose(value: Any, name: str) -> Optional[dict]:
    """A (6,) or (3,) pose argument (x, y, z mm; rx, ry, rz deg) as the requests' pose object."""
    if value is None:
        return None
    a = _np.asarray(value, dtype=float)
    if a.shape not in ((3,), (6,)):
        raise _invalid(name, f"shape {a.shape}", "expected (6,): x, y, z mm, rx, ry, rz deg (or (3,))")
    pose = {"position_mm": a[:3].tolist()}
    if a.shape == (6,):
        pose["rotation_deg"] = a[3:].tolist()
    return pose


def _workspace(grid: Optional[Mapping[str, Any]], poses_mm_deg: Any) -> Optional[dict]:
    if grid is not None and poses_mm_deg is not None:
        raise TypeError("give grid or poses_mm_deg, not both")
    if grid is not None:
        return {"grid": grid}
    if poses_mm_deg is not None:
        p = _np.atleast_2d(_np.asarray(poses_mm_deg, dtype=float))
        if p.ndim != 2 or p.shape[1] != 6:
            raise _invalid("poses_mm_deg", f"shape {p.shape}", "expected shape (n, 6)")
        return {"poses": [{"position_mm": row[:3], "rotation_deg": row[3:]} for row in p.tolist()]}
    return None


def move(request: Request = None, *, request_file: Optional[PathLike] = None,
         geometry: Optional[Geometry] = None, preset: Optional[str] = None,
         goal_mm_deg: Any = None, start_mm_deg: Any = None, space: Optional[str] = None,
         blend: Optional[str] = None, steps: Optional[int] = None,
         check_stroke: Optional[bool] = None, max_iterations: Optional[int] = None) -> Move:
    """One sampled move between two poses, as `hexaglide motion --request FILE --json`.

    The request is the motion request JSON form (include/hexaglide/io/motion_json.hpp): a dict,
    JSON text or `request_file`, keyword arguments on top. goal_mm_deg / start_mm_deg: (6,) poses
    (x, y, z of the platform origin in B, mm; rx, ry, rz deg, R_BP = Rz·Ry·Rx) or (3,) positions;
    the start defaults to the geometry's home. space: 'joint' (joints blended, poses by FK; the
    default) or 'task' (straight line, joints by IK). blend: 'linear', 'smoothstep' or
    'equal_velocity' (joint only). steps: intervals, 1..100000 (default 50). A failed move is a
    value (Move.status, Move.reason); bad input raises InvalidInput ('/goal', '/steps', ...).
    """
    fields = dict(_geometry_fields(geometry, preset), goal=_pose(goal_mm_deg, "goal_mm_deg"),
                  start=_pose(start_mm_deg, "start_mm_deg"), space=space, blend=blend, steps=steps,
                  check_stroke=check_stroke, max_iterations=max_iterations)
    return _hexaglide._move(_with_geometry(_request_text(request, request_file, fields)))


def spiral(request: Request = None, *, request_file: Optional[PathLike] = None,
           geometry: Optional[Geometry] = None, preset: Optional[str] = None,
           step_mm: Optional[float] = None, max_radius_mm: Optional[float] = None,
           center_mm_deg: Any = None, direction: Optional[str] = None,
           start_direction: Optional[str] = None, yaw_deg: Optional[float] = None,
           blend: Optional[str] = None, steps_per_leg: Optional[int] = None,
           check_stroke: Optional[bool] = None, max_iterations: Optional[int] = None) -> Spiral:
    """A rectangular spiral search around a center, as `hexaglide spiral --request FILE --json`.

    step_mm (> 0) and max_radius_mm (>= step_mm) are required; center_mm_deg (6,) or (3,)
    (default: home); direction 'ccw' (default, seen from above) or 'cw'; start_direction '+x',
    '+y', '-x', '-y' of the spiral frame (B turned by yaw_deg about z); each leg is one joint-space
    move (blend, steps_per_leg: default 20). Failures are values (Spiral.status, failed_leg).
    """
    fields = dict(_geometry_fields(geometry, preset), step_mm=step_mm, max_radius_mm=max_radius_mm,
                  center=_pose(center_mm_deg, "center_mm_deg"), direction=direction,
                  start_direction=start_direction, yaw_deg=yaw_deg, blend=blend,
                  steps_per_leg=steps_per_leg, check_stroke=check_stroke,
                  max_iterations=max_iterations)
    return _hexaglide._spiral(_with_geometry(_request_text(request, request_file, fields)))


def _map(kind: str, request: Request, request_file: Optional[PathLike], fields: dict,
         progress: Optional[Callable[[int, int], Optional[bool]]]) -> Any:
    fields = dict(fields, kind=kind)
    return _hexaglide._map(_with_geometry(_request_text(request, request_file, fields)), progress)


def deviation_map(request: Request = None, *, request_file: Optional[PathLike] = None,
                  geometry: Optional[Geometry] = None, preset: Optional[str] = None,
                  grid: Optional[Mapping[str, Any]] = None, poses_mm_deg: Any = None,
                  start_mm_deg: Any = None, blends: Optional[Sequence[str]] = None,
                  steps: Optional[int] = None, check_stroke: Optional[bool] = None,
                  max_iterations: Optional[int] = None, threads: Optional[int] = None,
                  progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> DeviationMap:
    """For every goal of a workspace: the joint-space move from the start and its largest deviation
    from the straight line, as `hexaglide map --request FILE --json` with kind 'deviation'.

    The workspace: grid={'x_mm': {'min', 'max', 'step'}, 'y_mm': ..., 'z_mm': ..., 'rotation_deg':
    [rx, ry, rz]} or poses_mm_deg=(n, 6) goals (x, y, z mm in B; rx, ry, rz deg). start_mm_deg
    (default: home); blends (default all three); steps per move (default 50); threads (0: all
    cores; results do not depend on it). progress(goals_done, goals_total) may return False to
    cancel (result.cancelled); it is called from the core's worker threads (with the GIL).
    """
    fields = dict(_geometry_fields(geometry, preset), workspace=_workspace(grid, poses_mm_deg),
                  start=_pose(start_mm_deg, "start_mm_deg"),
                  blends=list(blends) if blends is not None else None, steps=steps,
                  check_stroke=check_stroke, max_iterations=max_iterations, threads=threads)
    return _map("deviation", request, request_file, fields, progress)


def conditioning_map(request: Request = None, *, request_file: Optional[PathLike] = None,
                     geometry: Optional[Geometry] = None, preset: Optional[str] = None,
                     grid: Optional[Mapping[str, Any]] = None, poses_mm_deg: Any = None,
                     check_stroke: Optional[bool] = None, threads: Optional[int] = None,
                     progress: Optional[Callable[[int, int], Optional[bool]]] = None) -> ConditioningMap:
    """Local motion quality (condition number, manipulability, error amplification, nonlinearity,
    curvature) at every pose of a workspace, as `hexaglide map --request FILE --json` with kind
    'conditioning'. The workspace as in deviation_map; progress(points_done, points_total) may
    return False to cancel (result.cancelled).
    """
    fields = dict(_geometry_fields(geometry, preset), workspace=_workspace(grid, poses_mm_deg),
                  check_stroke=check_stroke, threads=threads)
    return _map("conditioning", request, request_file, fields, progress)


# ---- commissioning --------------------------------------------------------------------------------

def plan(request: Request = None, *, request_file: Optional[PathLike] = None,
         geometry: Optional[Geometry] = None, preset: Optional[str] = None,
         **fields: Any) -> CalibrationPlan:
    """A D-optimal calibration plan, as `hexaglide plan --request FILE --json`.

    The request is the plan request JSON form (docs/commissioning.md; io::plan_options_from_json):
    a dict, JSON text or `request_file`; keyword arguments set its fields: stops (measured stops)
    or target_accuracy_mm (the smallest N reaching it, up to max_stops), instrument={'kind':
    'position' | 'pose', 'position_noise_mm', 'rotation_noise_deg'}, workspace={'half_range_xy_mm',
    'half_range_z_mm', 'half_range_rotation_deg'}, effects=['backlash', 'lead_scale',
    'lead_periodic', 'thermal_growth'], candidates, exchange_passes, reference_every, order_trials,
    nonlinear_draws (noise draws of the covariance's nonlinear part, default 100; 0: linear only),
    screw_lead_mm, speed_mm_per_s, dwell_s, seed. Without a request, stops defaults to 60 (as the
    CLI without --request). Raises InvalidInput naming the field ('/stops', '/effects/0').
    """
    if request is None and request_file is None and "stops" not in fields and "target_accuracy_mm" not in fields:
        fields["stops"] = 60
    merged = dict(_geometry_fields(geometry, preset), **fields)
    return _hexaglide._plan(_with_geometry(_request_text(request, request_file, merged)))


def predict_plan(targets_mm_deg: Any, request: Request = None, *, reference: Optional[Sequence[bool]] = None,
                 request_file: Optional[PathLike] = None, geometry: Optional[Geometry] = None,
                 preset: Optional[str] = None, **fields: Any) -> PlanPrediction:
    """The prediction plan() makes, for a program you give (e.g. random stops, to compare with it).

    targets_mm_deg: (n, 6) stops in execution order (x, y, z mm in B; rx, ry, rz deg), each
    commanded by the nominal IK (a target out of reach or beyond a stroke raises InvalidInput
    'targets_mm_deg/<k>'); reference: (n,) bool, the stops that are repeated reference stops. The
    request / keyword fields are plan()'s (instrument, workspace, effects, speed_mm_per_s, dwell_s,
    seed: the candidates the accuracy is evaluated over). Times and directions follow from the
    order as in plan() (home first, homed from below).
    """
    merged = dict(_geometry_fields(geometry, preset), **fields)
    text = _with_geometry(_request_text(request, request_file, merged))
    mask = None if reference is None else [bool(v) for v in _np.asarray(reference).ravel().tolist()]
    return _hexaglide._predict_plan(text, targets_mm_deg, mask)


def register(tracker: Union[str, PathLike], geometry: Optional[Geometry] = None, *,
             preset: Optional[str] = None, fit_geometry: Optional[bool] = None,
             loss: Optional[str] = None, loss_scale: Optional[float] = None,
             reject_sigma: Optional[float] = None, reflector_guess_P_mm: Any = None) -> Registration:
    """Registers a laser tracker recording to the machine, as `hexaglide register --json`.

    tracker: the path of a tracker CSV (docs/commissioning.md: reflector<k>_x_mm.. columns in the
    tracker frame) or its text (anything containing a newline). Fits the tracker frame in B, the
    reflector offsets on the platform (P) and, unless fit_geometry=False, the geometry jointly;
    loss 'huber' (default) or 'cauchy', loss_scale (robust sigmas, default 2.5), reject_sigma
    (default 6); reflector_guess_P_mm: (k, 3) starting guesses, mm. Registration.recording is the
    base-frame recording for diagnose(). Raises InvalidInput ('line 12, column reflector1_x_mm',
    '/stops', '/reject_sigma').
    """
    text = str(tracker)
    if "\n" not in text:
        with open(tracker, encoding="utf-8") as f:
            text = f.read()
    guess = None
    if reflector_guess_P_mm is not None:
        guess = _np.atleast_2d(_np.asarray(reflector_guess_P_mm, dtype=float)).tolist()
    fields = dict(_geometry_fields(geometry, preset), tracker_csv=text, fit_geometry=fit_geometry,
                  loss=loss, loss_scale=loss_scale, reject_sigma=reject_sigma,
                  reflector_guess_P_mm=guess)
    return _hexaglide._register(_with_geometry(_request_text(None, None, fields)))


def _model_field(model: Any) -> dict:
    """A calibrated model argument as the compensation request's 'calibrated_model' / 'diagnosis'."""
    if isinstance(model, Diagnosis):
        return {"calibrated_model": _json.loads(model.calibrated_model_json())}
    if isinstance(model, str) and not model.lstrip().startswith("{"):
        with open(model, encoding="utf-8") as f:
            model = f.read()
    elif isinstance(model, _os.PathLike):
        with open(model, encoding="utf-8") as f:
            model = f.read()
    document = _json.loads(model) if isinstance(model, str) else dict(model)
    if isinstance(document, dict) and "calibrated_model" in document:
        return {"diagnosis": document}
    return {"calibrated_model": document}


def compensate(model: Any, geometry: Optional[Geometry] = None, *, preset: Optional[str] = None,
               poses_mm_deg: Any = None, direction_of_travel: Optional[int] = None,
               temperature_rise_K: Optional[float] = None, running_time_h: Optional[float] = None,
               load_N: Optional[float] = None, formats: Union[None, str, Sequence[str]] = None,
               rows: Optional[int] = None,
               reference_temperature_C: Optional[float] = None) -> Compensation:
    """Corrected joint commands and controller exports from a calibrated model (`hexaglide compensate`).

    model: a Diagnosis, or a calibrated model / diagnosis report as a dict, JSON text or file path
    (`hexaglide diagnose --save-model`). geometry: the nominal geometry (default: the paper
    prototype). poses_mm_deg: (n, 6) poses visited in order (x, y, z mm in B; rx, ry, rz deg;
    at most 100000): Compensation.q_mm are the corrected commands, each joint's direction of travel
    from the move into the pose (the first: direction_of_travel, 1 or -1). temperature_rise_K,
    running_time_h, load_N: the thermal and load signals. formats: export formats
    (export_formats(); 'all' for every one) for Compensation.files; rows: table rows (2..256,
    default 201); reference_temperature_C (default 20). to_json() is the CLI's --json output.
    Raises InvalidInput with the API's pointers ('/calibrated_model/geometry', '/rows', '/formats/0').
    """
    if isinstance(formats, str):
        formats = [f["name"] for f in export_formats()] if formats == "all" else [formats]
    context = {k: v for k, v in (("direction_of_travel", direction_of_travel),
                                 ("temperature_rise_K", temperature_rise_K),
                                 ("running_time_h", running_time_h), ("load_N", load_N))
               if v is not None}
    fields = dict(_geometry_fields(geometry, preset), **_model_field(model),
                  context=context or None, rows=rows, reference_temperature_C=reference_temperature_C,
                  formats=list(formats) if formats is not None else None)
    return _hexaglide._compensate(_with_geometry(_request_text(None, None, fields)), poses_mm_deg,
                                  formats is not None)


# ---- design checks --------------------------------------------------------------------------------

def check(budget: Union[Mapping[str, Any], str, PathLike], candidates: Any = None, *,
          model: Any = None, recording: Union[None, Recording, PathLike] = None,
          progress: Optional[Callable[[int, int, float, str], Optional[bool]]] = None) -> CheckResult:
    """Candidate geometries against an accuracy budget, as `hexaglide check --budget FILE --json`.

    budget: the budget JSON form (docs/check.md) as a dict, JSON text or file path. candidates: a
    Geometry, a preset name, a geometry JSON file path, or a list of them (default: the paper
    prototype); named as the CLI names them (a file: 'NAME (PATH)'). model: a calibrated model
    (Diagnosis, dict, JSON text or path; `diagnose --save-model`) or recording: a Recording or CSV
    path diagnosed against each candidate, for predicted_accuracy limits. progress(candidate_index,
    candidates, fraction, stage) may return False to cancel (result.cancelled). CheckResult.passed
    is the CLI's exit code 0; markdown(), junit_xml() and to_json() are its reports.
    Raises InvalidInput naming the budget field ('/limits/2/max_mm').
    """
    if isinstance(budget, Mapping):
        budget_text = _json.dumps(dict(budget), default=_to_plain)
    elif isinstance(budget, str) and budget.lstrip().startswith("{"):
        budget_text = budget
    else:
        with open(budget, encoding="utf-8") as f:
            budget_text = f.read()
    if candidates is None:
        candidates = ["paper-prototype"]
    elif isinstance(candidates, (Geometry, str, _os.PathLike)):
        candidates = [candidates]
    named = []
    for c in candidates:
        if isinstance(c, Geometry):
            named.append((c.name, c))
        elif isinstance(c, str) and not c.endswith(".json") and _os.sep not in c:
            named.append((c, Geometry.preset(c)))
        else:
            g = Geometry.from_file(c)
            named.append((f"{g.name} ({c})" if g.name else str(c), g))
    model_text, model_source = None, ""
    if model is not None:
        if isinstance(model, Diagnosis):
            model_text, model_source = model.calibrated_model_json(), "diagnosis"
        elif isinstance(model, Mapping):
            model_text, model_source = _json.dumps(dict(model)), "model"
        elif isinstance(model, str) and model.lstrip().startswith("{"):
            model_text, model_source = model, "model"
        else:
            with open(model, encoding="utf-8") as f:
                model_text, model_source = f.read(), f"model {model}"
    recording_source = ""
    if recording is not None and not isinstance(recording, Recording):
        recording_source = f"diagnosis of recording {recording}"
        recording = read_recording(recording)
    elif recording is not None:
        recording_source = "diagnosis of recording"
    return _hexaglide._check(budget_text, named, model_text, model_source, recording, recording_source, progress)


# ---- recording assembly ---------------------------------------------------------------------------

class Assembly:
    """A recording assembled from a controller's joint trace and an instrument's pose trace.

    recording: the Recording (one row per stop; rejected stops unmeasured). report: what was done
    (sources, clock fit offset_s/drift_ppm with sigmas, settling, thresholds, per stop its window,
    samples, sd, creep, accepted and reason; mm and degrees), as the CLI's `--report FILE`.
    """

    def __init__(self, recording_csv: str, report_json: str, recording: Recording) -> None:
        self.recording = recording
        self._csv = recording_csv
        self._report_json = report_json
        self.report = _json.loads(report_json)

    @property
    def stops(self) -> list:
        """Per stop found: {'stop', 'accepted', 'reason', 'samples', ...} (the report's list)."""
        return self.report.get("stops", [])

    @property
    def accepted(self) -> _np.ndarray:
        """(n,) bool: the stop was measured (its row of the recording has a pose)."""
        return _np.array([bool(s.get("accepted")) for s in self.stops], dtype=bool)

    def to_json(self) -> str:
        """The report JSON, as `hexaglide recording assemble --report FILE` writes it (without its final newline)."""
        return self._report_json

    def to_dict(self) -> dict:
        return _json.loads(self._report_json)

    def to_csv(self) -> str:
        """The recording CSV (the HTTP API's recording_csv: its comment names the service)."""
        return self._csv


def _trace_text(value: Union[str, PathLike]) -> Tuple[str, str]:
    """(text, name) of a trace argument: a path (named by it) or the text itself (contains a newline)."""
    text = str(value)
    if "\n" in text:
        return text, ""
    with open(value, encoding="utf-8") as f:
        return f.read(), text


def assemble(joints: Union[str, PathLike], measurements: Union[str, PathLike], *,
             covariates: Union[None, str, PathLike] = None, covariates_clock: Optional[str] = None,
             joints_format: Optional[str] = None, period_s: Optional[float] = None,
             columns: Optional[Sequence[str]] = None,
             joint_column_mapping: Optional[Mapping[str, str]] = None,
             joint_time_scale_s: Optional[float] = None,
             measurement_column_mapping: Optional[Mapping[str, str]] = None,
             measurement_time_scale_s: Optional[float] = None, min_quality: Optional[float] = None,
             **options: Any) -> Assembly:
    """A controller trace and an instrument trace (each on its own clock) joined into a recording,
    as `hexaglide recording assemble` (docs/recording-assembly.md).

    joints: LinuxCNC halsampler output or a CSV (t_s, q1_mm..q6_mm), a path or the text;
    joints_format 'auto' (default), 'halsampler' or 'csv'; period_s (halsampler sample period, s),
    columns (halsampler pin names), joint_column_mapping {role: header}, joint_time_scale_s.
    measurements: the instrument CSV (t_s, x_mm, y_mm, z_mm, optional rx_deg.., quality, valid);
    measurement_column_mapping, measurement_time_scale_s, min_quality. covariates: a log (t_s,
    temp_C, ...) on the 'joints' (default) or 'measurements' clock. options: still_tolerance_mm,
    min_dwell_s, clock ('offset_and_drift', 'offset', 'shared'), max_clock_offset_s, min_settle_s,
    settle_band_sigma, end_guard_s, min_samples, min_valid_fraction, max_spread_mm, max_creep_mm.
    Raises InvalidInput with the API's pointers ('/joints/text', '/options/min_dwell_s'), the
    reason keeping the file name, line and column.
    """
    joints_text, joints_name = _trace_text(joints)
    measurements_text, measurements_name = _trace_text(measurements)
    jb = {"text": joints_text, "name": joints_name or None, "format": joints_format, "period_s": period_s,
          "columns": list(columns) if columns is not None else None,
          "column_mapping": dict(joint_column_mapping) if joint_column_mapping is not None else None,
          "time_scale_s": joint_time_scale_s}
    mb = {"text": measurements_text, "name": measurements_name or None,
          "column_mapping": dict(measurement_column_mapping) if measurement_column_mapping is not None else None,
          "time_scale_s": measurement_time_scale_s, "min_quality": min_quality}
    body: dict = {"joints": {k: v for k, v in jb.items() if v is not None},
                  "measurements": {k: v for k, v in mb.items() if v is not None}}
    if covariates is not None:
        text, name = _trace_text(covariates)
        cb = {"text": text, "name": name or None, "clock": covariates_clock}
        body["covariates"] = {k: v for k, v in cb.items() if v is not None}
    if options:
        body["options"] = options
    csv, report, recording = _hexaglide._assemble(_json.dumps(body, default=_to_plain))
    return Assembly(csv, report, recording)
