// A measured recording: commanded joints and measured platform poses per stop, in execution order.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {

// Pose components in the order of Pose::components(): x, y, z (mm), rx, ry, rz (rad).
enum PoseComponent { kX = 0, kY = 1, kZ = 2, kRx = 3, kRy = 4, kRz = 5 };
// Their names without units, in that order (the residual series of the diagnosis); with units
// they are kPoseComponentNames (kinematics/pose.hpp), the recording's columns.
inline constexpr const char* kPoseAxisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

// One measured stop. measured_pose holds the instrument's reading of the platform frame in B
// (position in mm, R_BP = Rz(rz)·Ry(ry)·Rx(rx) as Euler angles in rad); a component whose
// `measured` flag is false was not measured for this stop and its value is meaningless.
struct RecordedStop {
  JointVector q_mm = JointVector::Zero();  // commanded joint travel from home, mm
  Vector6 measured_pose = Vector6::Zero();
  std::array<bool, 6> measured = {true, true, true, true, true, true};
  int line = 0;  // 1-based line of the source text (0 if the stop was not read from text)

  bool position_measured() const { return measured[kX] && measured[kY] && measured[kZ]; }
  bool full_pose_measured() const;
};

// A named per-stop signal from the recording (temp_C, load_N, ...), one value per stop.
struct Covariate {
  std::string name;
  std::vector<double> values;
};

// How one stop's measurement was averaged from an instrument trace (recording assembly,
// docs/recording-assembly.md): the CSV columns dwell_s, n_samples, x_sd_mm ... rz_sd_deg.
struct StopAveraging {
  double dwell_s = 0.0;             // how long the joints stood still, s (NaN if not recorded)
  int samples = 0;                  // instrument samples averaged (0 if not recorded)
  Vector6 sd = Vector6::Zero();     // their standard deviation per pose component (mm; rad)
  std::array<bool, 6> sd_measured = {false, false, false, false, false, false};
};

struct Recording {
  std::vector<RecordedStop> stops;    // in the order the machine executed them
  std::vector<double> time_s;         // seconds since the start, one per stop; empty if not recorded
  std::vector<Covariate> covariates;  // other numeric columns, in column order
  std::vector<StopAveraging> averaging;  // one per stop if assembled from traces; else empty

  bool has_time() const { return !time_s.empty(); }
  // The covariate called `name`, or nullptr.
  const Covariate* covariate(const std::string& name) const;
};

// What the execution order says about each leg at each stop (index: stop, then leg).
struct MotionHistory {
  // Sign of the last non-zero move of the joint up to and including the move into this stop:
  // +1 (travelling towards +q), −1, or 0 before the joint has moved for the first time.
  std::vector<JointVector> direction;
  // |q − q at the last reversal of direction| in mm (travel since the joint last turned round;
  // from the first stop while it has not reversed yet).
  std::vector<JointVector> travel_since_reversal_mm;
};

// Moves smaller than `still_mm` in magnitude count as "not moved".
MotionHistory motion_history(const Recording& recording, double still_mm = 1e-9);

}  // namespace hexaglide
