#include "hexaglide/diagnosis/row_alignment.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace hexaglide;

namespace {

// Random positions (the predicted poses) measured with small errors; rows from `from` on hold the
// reading of the stop `shift` rows earlier.
struct Case {
  Recording recording;
  std::vector<Vector3> predicted;
  std::vector<bool> ok;
};

Case make_case(int n, int shift, int from, unsigned seed, double step_mm = 20.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-step_mm, step_mm);
  std::normal_distribution<double> error(0.0, 0.02);
  Case c;
  std::vector<Vector3> truth(n);
  for (int k = 0; k < n; ++k) {
    c.predicted.push_back(Vector3(u(rng), u(rng), 600.0 + u(rng)));
    truth[k] = c.predicted[k] + Vector3(error(rng), error(rng), error(rng));
  }
  c.ok.assign(n, true);
  c.recording.stops.resize(n);
  for (int k = 0; k < n; ++k) {
    int source = k;
    if (shift != 0 && k >= from) source = std::clamp(k - shift, 0, n - 1);
    c.recording.stops[k].measured_pose.head<3>() = truth[source];
  }
  return c;
}

}  // namespace

TEST(RowAlignment, NoShiftInAnAlignedRecording) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Case c = make_case(300, 0, 0, seed);
    const RowShift s = find_row_shift(c.recording, c.predicted, c.ok);
    EXPECT_FALSE(s.found) << s.text;
  }
}

TEST(RowAlignment, FindsTheShiftAndWhereItStarts) {
  for (int shift : {1, 2, -1}) {
    const Case c = make_case(300, shift, 170, 7);
    const RowShift s = find_row_shift(c.recording, c.predicted, c.ok);
    ASSERT_TRUE(s.found) << shift;
    EXPECT_EQ(s.shift_rows, shift);
    EXPECT_EQ(s.from_stop, 170);
    EXPECT_EQ(s.rows, 130);
    EXPECT_LT(s.realigned_rms_mm, 0.05);
    EXPECT_GT(s.recorded_rms_mm, 5.0);
    // Realigned: every stop from 170 on holds its own reading again, or none.
    const Recording r = realign_rows(c.recording, s);
    int unmeasured = 0;
    for (int k = 170; k < 300; ++k) {
      if (!r.stops[k].position_measured()) {
        ++unmeasured;
        continue;
      }
      EXPECT_LT((r.stops[k].measured_pose.head<3>() - c.predicted[k]).norm(), 0.2) << k;
    }
    EXPECT_EQ(unmeasured, std::abs(shift));
    for (int k = 0; k < 170; ++k) EXPECT_EQ(r.stops[k].measured_pose, c.recording.stops[k].measured_pose);
  }
}

TEST(RowAlignment, AWholeRecordingShiftedIsFound) {
  const Case c = make_case(200, 1, 0, 3);
  const RowShift s = find_row_shift(c.recording, c.predicted, c.ok);
  ASSERT_TRUE(s.found);
  EXPECT_EQ(s.shift_rows, 1);
  EXPECT_LE(s.from_stop, 1);  // the first row holds its own reading either way
}

TEST(RowAlignment, TooFewRowsOrUnmeasuredRowsAreNoEvidence) {
  Case c = make_case(15, 1, 5, 2);
  EXPECT_FALSE(find_row_shift(c.recording, c.predicted, c.ok).found);
  c = make_case(300, 1, 150, 4);
  for (int k = 150; k < 300; ++k) c.recording.stops[k].measured = {false, false, false, false, false, false};
  EXPECT_FALSE(find_row_shift(c.recording, c.predicted, c.ok).found);
}
