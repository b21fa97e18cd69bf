// The JSON form of a geometry optimization request and of its result.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "hexaglide/design/optimizer.hpp"

namespace hexaglide::io {

// Request (every field but the geometry is optional; defaults in brackets):
// {"preset": "paper-prototype"} or {"geometry": {...}}      the start geometry, exactly one
// "design_space": {
//    "parameterization": "symmetric" | "free"                [symmetric]
//    "variables": {"<name>": {"free": bool, "min": v, "max": v} or {"free": bool, "max_change": d}}
//        names and default bounds as design_space.hpp; units as the name. max_change: bounds
//        start ± d. With "free", a name without its "leg<i>." prefix ("base_anchor_z_mm",
//        "bar_length_mm") sets that variable of all six legs; a per-leg name overrides it.
// }
// "tolerances": as a study request      [the paper's combined: bar_length_mm 0.2,
//                                        axis_position_mm 0.1, axis_orientation_arcmin 20]
// "workspace": {"grid": ...} or {"poses": [...]} as a study request, but positions are OFFSETS
//              from the home position (the home's z is a design variable); at most 10000 poses
//                                       [x_mm, y_mm: −30..30 step 5; z_mm: 0..0; 169 poses]
// "objective": {"kind": "first_order" | "monte_carlo" [first_order],
//               "horizontal_weight" [1], "vertical_weight" [0], "yaw_weight_mm_per_deg" [0],
//               "samples_per_pose" [16] and "seed" [1] (monte_carlo only; poses × samples ≤ 100000)}
// "constraints": {"<name>": {"enabled": bool [true], "<limit_name>": v}} with name and limit
//               reach             min_bar_angle_deg  [10]
//               stroke            margin_mm          [0]
//               ball_joint        max_angle_deg      [25]
//               bar_clearance     bar_diameter_mm    [10]
//               condition_number  max                [2 × the start's, at least 10]
//               vertical_deviation max_mm            [the start's worst case]
//               footprint         max_radius_mm      [the start's largest anchor radius]
//               platform_size     min_radius_mm      [40]
//               actuator_spacing  min_mm             [60]
//               platform_joint_spacing min_mm        [20]
// "search": {"method": "slsqp" | "cobyla" [slsqp], "starts" [8], "seed" [1],
//            "max_evaluations" [20000], "time_limit_s" [120], "relative_tolerance" [1e-6],
//            "threads" [0: all cores]}
// "study": {"samples_per_pose" [100], "seed" [1]}       the Monte Carlo studies in the result
//            (poses × samples ≤ 2e6)
// "pareto": {"footprint_radii_mm": [...] [1, 1.25, 1.5, 2 × the footprint limit; [] for none],
//            "max_evaluations_per_point" [2000]}
// Unknown fields are refused. Throws InvalidInput naming the JSON pointer, e.g.
// "/design_space/variables/base_radius_mm/min", "/constraints/footprint/max_radius_mm".
OptimizationRequest optimization_request_from_json(const nlohmann::json& request);

// Result:
// {"library_version", "status": "optimized" | "infeasible" | "cancelled",
//  "stop_reason": "completed" | "evaluation_budget" | "time_limit" | "cancelled",
//  "message", "evaluations", "wall_s",
//  "worst_violation" (normalized; ≤ 1e-6 is feasible; null if none could be evaluated),
//  "worst_constraint" (name, "" if none),
//  "parameterization", "method", "seed", "objective": {...as the request}, "tolerances",
//  "variables": [{"name", "free", "min", "max", "start", "optimum" (null without optimum)}],
//  "start": DESIGN, "optimum": DESIGN or null,
//  "comparison": {"objective_mm": {"start", "optimum"},
//                 "monte_carlo_max_horizontal_mm": {"start", "optimum", "improvement"},
//                 "table": [6 × {"component": "dx_mm" ... "rz_deg",
//                                "start": {"max", "mean", "s"}, "optimum": {"max", "mean", "s"}}]}
//                 (null fields where a side was not studied),
//  "starts": [{"origin", "initial_values": {name: v}, "nlopt_result", "evaluations", "returned_objective_mm",
//              "returned_worst_violation", "returned_feasible", "best_feasible_objective_mm"}],
//  "history": [{"evaluations", "start", "objective_mm", "worst_violation",
//               "best_feasible_objective_mm"}],
//  "pareto": [PARETO_POINT, ...]}
// PARETO_POINT: {"footprint_radius_mm", "feasible", "objective_mm", "monte_carlo_max_horizontal_mm",
//              "base_radius_mm", "active_constraints": [names], "evaluations",
//              "design_from_footprint_radius_mm" (null, or the smaller radius whose design the
//              monotone repair gave this point), "geometry" or null}
// DESIGN: {"geometry": (geometry_to_json: loadable as a geometry), "values": {name: v},
//          "computable", "feasible", "objective_mm", "worst_violation",
//          "first_order": {"max_horizontal_mm", "max_vertical_mm", "max_yaw_deg"},
//          "constraints": [10 × {"name", "enabled", "limit_name", "limit", "value", "violation",
//                                "satisfied", "active", "where"}],
//          "active_constraints": [names],
//          "monte_carlo": null or {"max_horizontal_mm", "study": (study_result_to_json, with the
//                                  first-order bounds; poses absolute)}}
// Non-finite numbers are null.
nlohmann::json optimization_result_to_json(const OptimizationRequest& request, const OptimizationResult& result);
// One PARETO_POINT of the result (the service assembles sharded sweeps from these).
nlohmann::json pareto_point_to_json(const ParetoPoint& point);

}  // namespace hexaglide::io
