// The open grid of the discovery dictionary: one generic matched-filter pre-scan over every
// (target direction, signal, shape, scanned constant) cell that no family of the dictionary spans,
// on the geometry-calibrated residual (no fit per cell), and a term for each of the best few cells.
// The coverage of the other families (the audit of issue 12, round 11) is grid_cell_covered, the
// one place it is written; docs/diagnosis.md carries the same table. The second order (issue 12,
// round 13): the same scan over a signal times a gain (GridGain), its audit grid_product_covered.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// Where a grid term acts (the target's column in the measured pose, per stop):
//  joint         one leg's joint travel (J_x_params column of its zero offset), site leg;
//  joint_all     every leg's joint alike, site all_legs;
//  dimension     one leg's geometric dimension (index: GridDimension), site geometry;
//  dimension_all that dimension of every leg alike, site geometry;
//  translation   the measured position along x, y or z (index 0..2): the platform, or the
//                instrument's zero (one column: a pose-site term cannot tell them apart), site
//                platform when the signal is the machine's own (pose, move, load, a leg's signal),
//                measurement when it is the environment's (time, stop order, temperature);
//  platform_rotation  the platform turning about x, y, z (index 0..2: rx, ry, rz), site platform;
//  instrument_rotation the instrument's frame turning about x, y, z at the home point (the
//                position moving through the lever arm p − p_home too), site measurement.
enum class GridTargetKind { joint, joint_all, dimension, dimension_all, translation, platform_rotation, instrument_rotation };
// A leg's dimensions the grid moves (base anchor radial, tangential; axis tilt t1, t2; platform
// joint x, y, z; bar length). The base anchor along the axis is the joint's own travel (the
// joint row), not scanned twice.
enum class GridDimension { base_radial, base_tangential, axis_tilt_1, axis_tilt_2, platform_x, platform_y, platform_z, bar_length };

// The signals (per stop; the leg's own for the per-leg ones):
//  time (t − t0)/h; stop (the stop index); temperature (temp_C − its first value, lagged by
//  0, 0.06 or 0.25 of the run: GridCell::lag_s); load (load_N); pose (commanded pose component,
//  index 0..5); move_sign, move_size (the sign and the size of the last commanded move of pose
//  component index, from home before the first stop); per leg: leg_force (axial force, N),
//  direction (of travel), reversal_travel (travel since the last reversal, mm), travel (q, mm),
//  usage (accumulated travel Σ|Δq|, mm).
enum class GridSignal { time, stop, temperature, load, pose, move_sign, move_size, leg_force, direction, reversal_travel, travel, usage };
// The shapes s(x): linear x; quadratic u², u = 2(x − lo)/(hi − lo) − 1; sine sin and cos of
// 2π(x − lo)/P; step tanh((x − c)/w); ramp w·ln(1 + e^((x − c)/w)); bump exp(−((x − c)/w)²);
// saturating 1 − exp(−(x − lo)/c). A signal with at most three distinct values (a sign) takes the
// linear shape only (its sign).
enum class GridShape { linear, quadratic, sine, step, ramp, bump, saturating };

// The second order of the grid (issue 12, round 13): a cell's signal A (linear: its value less its
// mean over the scanned stops; a sign-like one its sign) multiplied by a gain of a second signal B:
//  sign_or_linear  B itself: a sign (a leg's direction; the sign of the last move of a pose
//                  component) as it is, a covariate (load_N, the temperature rise) less its mean;
//  quadratic       u_B² less its mean, u_B = 2(B − lo)/(hi − lo) − 1 (the load, the temperature);
//  from_stop       1 from a change point on (stop index ≥ GridCell::change_stop: an effect that
//                  begins there), the change point scanned at every stop of the middle 90 %;
//  until_stop      1 before it (an effect that ends there).
// A step in the stop order is one in time wherever the stops are in time order (every indicator
// of "from this stop on" is one of "from this time on"): the change point is scanned once, in stop
// order, and read in both. `none`: a first-order cell.
enum class GridGain { none, sign_or_linear, quadratic, from_stop, until_stop };

const char* to_string(GridTargetKind t);
const char* to_string(GridGain g);
const char* to_string(GridDimension d);
const char* to_string(GridSignal s);
const char* to_string(GridShape s);

// True where a family of the dictionary (or the library) already spans the cell: the coverage
// audit, written once. index: the target's (dimension, axis); signal_index: the pose component of
// pose/move_sign/move_size signals.
bool grid_cell_covered(GridTargetKind target, int index, GridSignal signal, int signal_index, GridShape shape);

// The product counterpart, written once: true where a family of the dictionary spans the product
// of signal A (linear) and gain B at the target (the signal products of the leg site, direction,
// load, time and travel pairwise, direction × usage, temperature × travel; the pose products with
// the load and the temperature; the measurement lag's part with the load, the temperature and a
// step from one stop on). The gain signals scanned: direction, move_sign, load, temperature
// (sign_or_linear, quadratic) and stop (from_stop, until_stop).
bool grid_product_covered(GridTargetKind target, int index, GridSignal a, int a_index, GridSignal b, int b_index, GridGain gain);
// The product audit as docs/diagnosis.md prints it (a markdown table read from
// grid_product_covered: per target row and gain column, the A signals covered / scanned).
std::string grid_product_coverage_table();

struct GridCell {
  GridTargetKind target = GridTargetKind::joint;
  int leg = -1;    // joint, dimension: the leg (0-based); −1 otherwise
  int index = 0;   // dimension: GridDimension; translation, rotations: the axis 0..2
  GridSignal signal = GridSignal::time;
  int signal_index = 0;  // pose, move_sign, move_size: the pose component 0..5
  double lag_s = 0.0;    // temperature: its first-order lag
  GridShape shape = GridShape::linear;
  double centre = 0.0;  // step, ramp, bump: the centre; sine: the period; saturating: the constant (signal's unit)
  double width = 0.0;   // step, ramp, bump: the width (signal's unit)
  double lo = 0.0, hi = 0.0;  // the signal's range over the scanned stops
  double statistic = 0.0;     // the pre-scan's T
  int constants = 0;          // the scanned constants of the shape (each ln(n) in the BIC)
  // The second order (gain != none; shape is then linear):
  GridGain gain = GridGain::none;
  GridSignal gain_signal = GridSignal::stop;
  int gain_index = 0;          // move_sign: the pose component
  int change_stop = -1;        // from_stop, until_stop: the first stop (recording's index) of the new level
  double a_mean = 0.0;         // A's mean over the scanned stops (the product reads A − a_mean)
  double gain_mean = 0.0;      // sign_or_linear (a covariate), quadratic: the gain's mean subtracted
  double gain_lo = 0.0, gain_hi = 0.0;  // quadratic: B's range
};

// The pre-scan. The residual r_k (x, y, z mm and rx, ry, rz rad where finite) is scaled to unit
// variance per kind (position, rotation); for each target its column a_k at every stop (from
// J_x_params of the nominal geometry at the commanded pose; a dimension's column less its
// least-squares share of its leg's joint column, all legs: of the joints' sum) likewise; for each
// cell the shape column x_k (de-meaned over the scanned stops) gives T = (Σ x_k·a_k·r_k)² /
// Σ x_k²·|a_k|² (a χ²₁ under noise; a sine: the sum of its sine's and cosine's). Every (target,
// signal, shape, constant) is scored — a per-leg signal at that leg's targets, a recording-wide one
// at every target — by two matrix products (shapes × stops by stops × targets). The stop order is
// left out where it is one signal with the running time (|r| > 0.995). A gap cell passes when its
// T exceeds the gate (40: a χ²₁ tail of 2.5e-10, below 1e-4 over the ≈ 1e5 cells of a recording),
// exceeds every covered cell's T at its own target, and still exceeds the gate once its column is
// made orthogonal to those of the three strongest covered cells (distinct target and signal) that
// score more than it (what a family of the dictionary reads is left to that family). The best cell
// per (target, signal), the `count` strongest. Empty with fewer than 50 scanned stops or no residual.
//
// Then the second order, on the same precomputed columns (the product of A's column with a gain is
// elementwise): every (target, A linear, gain) — a per-leg A or gain at that leg's targets only, A
// and B not one signal, A not time or the stop order with a change point (that is a ramp, a first-
// order shape) — scored by the same T; the change point by running sums over the stop order (every
// stop of the middle 90 % in O(stops) per (target, A)). A product cell passes when it is not
// covered (grid_product_covered), its T exceeds the gate, every covered cell's at its target and
// its own factors' first-order T (A's linear cell and the gain's), and, made orthogonal to its two
// factors' columns at its target, to the covered references that score more and to the first-order
// cells kept that score more, still exceeds the gate (a product must beat its own factors). The
// best per (target, A, gain signal), the `product_count` strongest, are appended after the
// first-order cells.
std::vector<GridCell> grid_candidates(const EffectSignals& signals, const Geometry& nominal, int count = 3,
                                      int product_count = 2);

// The term of one cell: one coefficient (a sine: two) along the target's column; its formula,
// site and physics reading generated from the cell; constant_count() the shape's scanned
// constants (the centre and width of a step, ramp or bump; a period; a saturating constant).
std::shared_ptr<const PhysicsEffect> grid_effect(const EffectSignals& signals, const Geometry& nominal, const GridCell& cell);

// The plain reading of a cell (a product's with its gain), e.g. "the platform moves along y with a saturating response to
// running time: a part warming toward a steady state".
std::string grid_cell_reading(const GridCell& cell);

// The dictionary's grid family, appended to `out` (discovery_dictionary registers it with this
// one call): one term per pre-scan candidate.
void add_grid_families(const EffectSignals& signals, const Geometry& nominal,
                       std::vector<std::shared_ptr<const PhysicsEffect>>& out);

}  // namespace hexaglide
