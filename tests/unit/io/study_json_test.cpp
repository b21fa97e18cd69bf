// Tests of hexaglide/io/study_json.hpp: malformed study requests are refused with the pointer of
// the field, the offending value and the reason; a valid request parses and its result serialises.
#include "hexaglide/io/study_json.hpp"

#include <gtest/gtest.h>

#include "invalid_input_check.hpp"
#include "hexaglide/study/paper_reference.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>
#include <nlohmann/json.hpp>
#include <string>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/units.hpp"

// The largest single heap allocation while tracking is on, to show that an oversized grid is
// refused before the pose list is allocated.
namespace {
std::atomic<bool> g_track_allocations{false};
std::atomic<std::size_t> g_largest_allocation{0};

void note_allocation(std::size_t n) {
  if (!g_track_allocations.load(std::memory_order_relaxed)) return;
  std::size_t current = g_largest_allocation.load();
  while (n > current && !g_largest_allocation.compare_exchange_weak(current, n)) {
  }
}

// Out of line so that the compiler does not pair an inlined free() with operator new.
__attribute__((noinline)) void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t n) {
  note_allocation(n);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void* operator new(std::size_t n, std::align_val_t align) {
  note_allocation(n);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }

using namespace hexaglide;
using io::json;

namespace {

using test::contains;
using test::expect_invalid;

constexpr double kHomeZ = 278.256;

json axis(double min, double max, double step) { return {{"min", min}, {"max", max}, {"step", step}}; }

// A valid request: the preset, bar-length tolerance, a 3 × 3 grid at the home height.
json valid_request() {
  return {{"preset", "paper-prototype"},
          {"tolerances", {{"bar_length_mm", 0.2}}},
          {"workspace",
           {{"grid", {{"x_mm", axis(-5, 5, 5)}, {"y_mm", axis(-5, 5, 5)}, {"z_mm", {{"min", kHomeZ}, {"max", kHomeZ}}}}}}},
          {"samples_per_pose", 5},
          {"seed", 7},
          {"z_reference", "first_sample"},
          {"threads", 1}};
}

InvalidInput request_error(const json& request) {
  return expect_invalid([&] { io::study_request_from_json(request); });
}

json pose_json(double x, double y, double z) { return {{"position_mm", {x, y, z}}}; }

}  // namespace

// --- valid requests ------------------------------------------------------------------------------

TEST(StudyRequestJson, GridRequestParsesIntoNinePosesWithTheOptions) {
  const io::StudyRequest r = io::study_request_from_json(valid_request());
  EXPECT_EQ(r.geometry.name, "paper-prototype");
  ASSERT_EQ(r.workspace.poses.size(), 9u);
  EXPECT_EQ(r.workspace.nx, 3);
  EXPECT_EQ(r.workspace.ny, 3);
  EXPECT_EQ(r.workspace.nz, 1);
  EXPECT_EQ(r.workspace.poses[0].position_B_mm, Vector3(-5, -5, kHomeZ));
  EXPECT_EQ(r.workspace.poses[1].position_B_mm, Vector3(0, -5, kHomeZ));  // x fastest
  EXPECT_EQ(r.workspace.poses[8].position_B_mm, Vector3(5, 5, kHomeZ));
  EXPECT_EQ(r.workspace.poses[4].R_BP, Matrix3::Identity());
  EXPECT_EQ(r.options.samples_per_pose, 5);
  EXPECT_EQ(r.options.seed, 7u);
  EXPECT_EQ(r.options.z_reference, ZReference::first_sample);
  EXPECT_EQ(r.options.threads, 1);
  EXPECT_EQ(r.options.tolerances.bar_length_mm, 0.2);
  EXPECT_EQ(r.options.tolerances.axis_position_mm, 0.0);
  EXPECT_EQ(r.options.tolerances.axis_orientation_arcmin, 0.0);
  EXPECT_EQ(r.options.tolerances.platform_joint_mm, 0.0);
  EXPECT_EQ(r.options.tolerances.joint_zero_offset_mm, 0.0);
}

TEST(StudyRequestJson, OptionsHaveTheirDocumentedDefaults) {
  json j = valid_request();
  for (const char* key : {"samples_per_pose", "seed", "z_reference", "threads"}) j.erase(key);
  const io::StudyRequest r = io::study_request_from_json(j);
  EXPECT_EQ(r.options.samples_per_pose, 100);
  EXPECT_EQ(r.options.seed, 1u);
  EXPECT_EQ(r.options.z_reference, ZReference::nominal);
  EXPECT_EQ(r.options.threads, 0);
}

TEST(StudyRequestJson, GridRotationIsInDegrees) {
  json j = valid_request();
  j["workspace"]["grid"]["rotation_deg"] = {0, 0, 90};
  const io::StudyRequest r = io::study_request_from_json(j);
  EXPECT_LT((r.workspace.poses[0].R_BP - rotation_from_euler(Vector3(0, 0, kPi / 2))).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(StudyRequestJson, PoseListWithInlineGeometry) {
  json j = valid_request();
  j.erase("preset");
  j["geometry"] = io::geometry_to_json(paper_prototype());
  j["geometry"]["name"] = "inline";
  j["workspace"] = {{"poses", {pose_json(1, 2, kHomeZ), {{"position_mm", {0, 0, kHomeZ}}, {"rotation_deg", {1, 0, 0}}}}}};
  const io::StudyRequest r = io::study_request_from_json(j);
  EXPECT_EQ(r.geometry.name, "inline");
  ASSERT_EQ(r.workspace.poses.size(), 2u);
  EXPECT_EQ(r.workspace.poses[0].position_B_mm, Vector3(1, 2, kHomeZ));
  EXPECT_NEAR(r.workspace.poses[1].euler_rad().x(), kRadPerDeg, 1e-15);
}

TEST(StudyRequestJson, SamplesPerPoseBoundsAreInclusive) {
  json j = valid_request();
  j["samples_per_pose"] = 1;
  EXPECT_EQ(io::study_request_from_json(j).options.samples_per_pose, 1);
  j["samples_per_pose"] = 1000000;
  EXPECT_EQ(io::study_request_from_json(j).options.samples_per_pose, 1000000);
  j["samples_per_pose"] = 4.0;  // an integral float is an integer
  EXPECT_EQ(io::study_request_from_json(j).options.samples_per_pose, 4);
}

TEST(StudyResultJson, SmallRunHasStatisticsPerComponentAndOneEntryPerPose) {
  const io::StudyRequest r = io::study_request_from_json(valid_request());
  const StudyResult result = run_tolerance_study(r.geometry, r.workspace, r.options);
  const json out = io::study_result_to_json(r, result, nullptr);

  EXPECT_EQ(out.at("samples_per_pose"), 5);
  EXPECT_EQ(out.at("seed"), 7);
  EXPECT_EQ(out.at("z_reference"), "first_sample");
  EXPECT_EQ(out.at("geometry_name"), "paper-prototype");
  EXPECT_EQ(out.at("grid_shape"), json::array({3, 3, 1}));
  EXPECT_EQ(out.at("tolerances").at("bar_length_mm"), 0.2);
  EXPECT_FALSE(out.contains("first_order"));

  const json& stats = out.at("statistics");
  ASSERT_EQ(stats.size(), 6u);
  for (const char* key : {"dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg"}) {
    SCOPED_TRACE(key);
    ASSERT_TRUE(stats.contains(key));
    const json& s = stats.at(key);
    EXPECT_EQ(s.size(), 3u);
    for (const char* field : {"max", "mean", "s"}) {
      ASSERT_TRUE(s.contains(field)) << field;
      ASSERT_TRUE(s.at(field).is_number()) << field;
      EXPECT_TRUE(std::isfinite(s.at(field).get<double>())) << field;
      EXPECT_GE(s.at(field).get<double>(), 0.0) << field;
    }
    EXPECT_GE(s.at("max").get<double>(), s.at("mean").get<double>());
  }
  // A bar tolerance of 0.2 mm moves the platform sideways: the statistics are not all zero.
  EXPECT_GT(stats.at("dx_mm").at("max").get<double>(), 0.01);
  EXPECT_EQ(stats.at("dx_mm").at("mean").get<double>(), result.statistics[0].mean);
  EXPECT_NEAR(stats.at("rz_deg").at("max").get<double>(), result.statistics[5].max * kDegPerRad, 1e-12);

  const json& poses = out.at("poses");
  ASSERT_EQ(poses.size(), 9u);
  for (const json& p : poses) {
    EXPECT_TRUE(p.contains("position_mm"));
    EXPECT_TRUE(p.contains("max_abs_deviation"));
    EXPECT_EQ(p.at("max_abs_deviation").size(), 6u);
    EXPECT_GE(p.at("worst_sample").get<int>(), 0);
    EXPECT_LT(p.at("worst_sample").get<int>(), 5);
  }
  EXPECT_EQ(poses[3].at("position_mm"), json::array({-5.0, 0.0, kHomeZ}));
}

TEST(StudyResultJson, FirstOrderBoundsAreIncludedWhenGiven) {
  const io::StudyRequest r = io::study_request_from_json(valid_request());
  const StudyResult result = run_tolerance_study(r.geometry, r.workspace, r.options);
  const FirstOrderResult first_order = first_order_propagation(r.geometry, r.workspace, r.options.tolerances);
  const json out = io::study_result_to_json(r, result, &first_order);
  ASSERT_TRUE(out.contains("first_order"));
  EXPECT_TRUE(out.at("first_order").at("worst_case_statistics").contains("dx_mm"));
  EXPECT_TRUE(out.at("poses")[0].contains("first_order"));
  EXPECT_GT(out.at("poses")[0].at("first_order").at("worst_case_horizontal_mm").get<double>(), 0.0);
}

TEST(StudyResultJson, MeanQuantileAndTheSamplesTheMaximumNeeds) {
  const io::StudyRequest r = io::study_request_from_json(valid_request());  // 5 samples per pose
  const StudyResult result = run_tolerance_study(r.geometry, r.workspace, r.options);
  const json out = io::study_result_to_json(r, result, nullptr);
  const json& sampling = out.at("sampling");
  EXPECT_EQ(sampling.at("quantile"), 0.95);
  EXPECT_EQ(sampling.at("confidence"), 0.95);
  EXPECT_EQ(sampling.at("samples_for_max_to_bound_quantile"), 59);  // 1 - 0.95^59 >= 0.95 > 1 - 0.95^58
  const json& p = out.at("poses")[4];
  EXPECT_DOUBLE_EQ(p.at("mean_abs_deviation").at("dx_mm").get<double>(), result.poses[4].mean_abs_deviation[0]);
  EXPECT_NEAR(p.at("mean_abs_deviation").at("rz_deg").get<double>(), result.poses[4].mean_abs_deviation[5] * kDegPerRad,
              1e-12);
  const json& q = p.at("quantile_abs_deviation");
  EXPECT_DOUBLE_EQ(q.at("estimate").at("dx_mm").get<double>(), result.poses[4].quantile_abs_deviation[0]);
  // 5 samples bound the 0.95 quantile from below (P(Bin(5, 0.95) < r) <= 0.025 for small r) but
  // not from above (0.95^5 > 0.025): the upper side is null, not a made-up number.
  EXPECT_DOUBLE_EQ(q.at("low").at("dx_mm").get<double>(), result.poses[4].quantile_low[0]);
  EXPECT_TRUE(q.at("high").at("dx_mm").is_null());
}

// --- geometry: preset or inline ---------------------------------------------------------------------

TEST(StudyRequestBadInput, MoreThan1e9FkSolvesIsRefusedAtSamplesPerPose) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(-50, 49, 1);  // 100 × 10 = 1000 poses
  j["workspace"]["grid"]["y_mm"] = axis(0, 9, 1);
  j["samples_per_pose"] = 1000000;                    // 1e9 FK solves: the limit itself
  EXPECT_EQ(io::study_request_from_json(j, false).workspace.poses.size(), 1000u);
  j["workspace"]["grid"]["x_mm"] = axis(-50, 50, 1);  // 1010 poses
  const InvalidInput e = expect_invalid([&] { io::study_request_from_json(j, false); });
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "1000000");
  EXPECT_EQ(e.reason(), "poses x samples = 1010000000 FK solves; a study may hold at most 1e9");
}

TEST(StudyRequestBadInput, NeitherPresetNorGeometry) {
  json j = valid_request();
  j.erase("preset");
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/preset");
  EXPECT_EQ(e.value(), "missing");
  EXPECT_TRUE(contains(e.reason(), "exactly one")) << e.reason();
}

TEST(StudyRequestBadInput, BothPresetAndGeometry) {
  json j = valid_request();
  j["geometry"] = io::geometry_to_json(paper_prototype());
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/geometry");
  EXPECT_EQ(e.value(), "both given");
  EXPECT_TRUE(contains(e.reason(), "exactly one")) << e.reason();
}

TEST(StudyRequestBadInput, UnknownPreset) {
  json j = valid_request();
  j["preset"] = "nope";
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/preset");
  EXPECT_EQ(e.value(), "nope");
  EXPECT_TRUE(contains(e.reason(), "unknown")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "paper-prototype")) << e.reason();
}

TEST(StudyRequestBadInput, GeometryErrorGetsTheGeometryPrefix) {
  json j = valid_request();
  j.erase("preset");
  j["geometry"] = io::geometry_to_json(paper_prototype());
  j["geometry"]["legs"][0]["bar_length_mm"] = -1.5;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/geometry/legs/0/bar_length_mm");
  EXPECT_EQ(e.value(), "-1.5");
  EXPECT_TRUE(contains(e.reason(), "positive")) << e.reason();
}

TEST(StudyRequestBadInput, GeometryMissingFieldGetsTheGeometryPrefix) {
  json j = valid_request();
  j.erase("preset");
  j["geometry"] = io::geometry_to_json(paper_prototype());
  j["geometry"]["legs"][4].erase("stroke_mm");
  EXPECT_EQ(request_error(j).pointer(), "/geometry/legs/4/stroke_mm");
}

TEST(StudyRequestBadInput, GeometryUnreachableHomeGetsTheGeometryPrefix) {
  json j = valid_request();
  j.erase("preset");
  j["geometry"] = io::geometry_to_json(paper_prototype());
  for (auto& leg : j["geometry"]["legs"]) leg["bar_length_mm"] = 10.0;
  EXPECT_EQ(request_error(j).pointer(), "/geometry/home/position_mm");
}

// --- workspace grid -----------------------------------------------------------------------------------

TEST(StudyRequestBadInput, GridZeroStep) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"]["step"] = 0;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/grid/x_mm/step");
  EXPECT_EQ(e.value(), "0");
  EXPECT_TRUE(contains(e.reason(), "positive")) << e.reason();
}

TEST(StudyRequestBadInput, GridNegativeStep) {
  json j = valid_request();
  j["workspace"]["grid"]["y_mm"]["step"] = -2.5;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/grid/y_mm/step");
  EXPECT_EQ(e.value(), "-2.5");
  EXPECT_TRUE(contains(e.reason(), "positive")) << e.reason();
}

TEST(StudyRequestBadInput, GridMaxBelowMin) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(5, -5, 1);
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/grid/x_mm/max");
  EXPECT_EQ(e.value(), "-5");
  EXPECT_TRUE(contains(e.reason(), "min")) << e.reason();
}

TEST(StudyRequestBadInput, GridStepMissingWhenMaxDiffersFromMin) {
  json j = valid_request();
  j["workspace"]["grid"]["y_mm"].erase("step");
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/grid/y_mm/step");
  EXPECT_EQ(e.value(), "missing");
}

TEST(StudyRequestBadInput, GridMissingAxis) {
  json j = valid_request();
  j["workspace"]["grid"].erase("z_mm");
  EXPECT_EQ(request_error(j).pointer(), "/workspace/grid/z_mm");
}

TEST(StudyRequestBadInput, GridUnknownAxisField) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"]["stpe"] = 1;
  EXPECT_EQ(request_error(j).pointer(), "/workspace/grid/x_mm/stpe");
}

TEST(StudyRequestBadInput, GridOfFourMillionPosesIsRefusedFastWithoutAllocatingIt) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(0, 1999, 1);
  j["workspace"]["grid"]["y_mm"] = axis(0, 1999, 1);
  g_largest_allocation = 0;
  g_track_allocations = true;
  const auto t0 = std::chrono::steady_clock::now();
  const InvalidInput e = request_error(j);
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  g_track_allocations = false;
  EXPECT_EQ(e.pointer(), "/workspace/grid");
  EXPECT_TRUE(contains(e.value(), "4000000")) << e.value();
  EXPECT_TRUE(contains(e.reason(), "1000000")) << e.reason();
  EXPECT_LT(elapsed_s, 0.5);
  EXPECT_LT(g_largest_allocation.load(), 1u << 20);  // bytes; the pose list would be ~400 MB
}

TEST(StudyRequestBadInput, GridWithAbsurdlyFineStepIsRefused) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(-1e300, 1e300, 1e-300);  // the count overflows a double
  g_largest_allocation = 0;
  g_track_allocations = true;
  const InvalidInput e = request_error(j);
  g_track_allocations = false;
  EXPECT_EQ(e.pointer(), "/workspace/grid");
  EXPECT_LT(g_largest_allocation.load(), 1u << 20);
}

TEST(StudyRequestBadInput, GridOfExactlyOneMillionPosesIsAccepted) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(-29.97, 29.97, 0.06);  // 1000 values, all reachable
  j["workspace"]["grid"]["y_mm"] = axis(-29.97, 29.97, 0.06);
  g_largest_allocation = 0;
  g_track_allocations = true;
  const size_t pose_count = io::study_request_from_json(j).workspace.poses.size();
  g_track_allocations = false;
  EXPECT_EQ(pose_count, 1000000u);
  // The allocation tracker works: it sees the pose list here (1e6 poses of 96 bytes).
  EXPECT_GE(g_largest_allocation.load(), 1000000u * sizeof(Pose));
}

// --- workspace pose list ----------------------------------------------------------------------------

TEST(StudyRequestBadInput, EmptyPoseList) {
  json j = valid_request();
  j["workspace"] = {{"poses", json::array()}};
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/poses");
  EXPECT_EQ(e.value(), "[]");
  EXPECT_TRUE(contains(e.reason(), "at least one")) << e.reason();
}

TEST(StudyRequestBadInput, BothGridAndPoses) {
  json j = valid_request();
  j["workspace"]["poses"] = {pose_json(0, 0, kHomeZ)};
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace");
  EXPECT_TRUE(contains(e.reason(), "exactly one of grid and poses")) << e.reason();
}

TEST(StudyRequestBadInput, NeitherGridNorPoses) {
  json j = valid_request();
  j["workspace"] = json::object();
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace");
  EXPECT_EQ(e.value(), "{}");
}

TEST(StudyRequestBadInput, PoseWithoutPosition) {
  json j = valid_request();
  j["workspace"] = {{"poses", {pose_json(0, 0, kHomeZ), {{"rotation_deg", {0, 0, 0}}}}}};
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/poses/1/position_mm");
  EXPECT_EQ(e.value(), "missing");
}

TEST(StudyRequestBadInput, MissingWorkspace) {
  json j = valid_request();
  j.erase("workspace");
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace");
  EXPECT_EQ(e.value(), "missing");
}

TEST(StudyRequestBadInput, UnreachableWorkspacePoseIsRefusedByThePoseListPointer) {
  json j = valid_request();
  j["samples_per_pose"] = 1;
  j["workspace"] = {{"poses", {pose_json(0, 0, kHomeZ), pose_json(1, 1, kHomeZ), pose_json(0, 0, 500)}}};
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/poses/2");
  EXPECT_TRUE(contains(e.value(), "500")) << e.value();
  EXPECT_TRUE(contains(e.reason(), "not reachable")) << e.reason();
  // The study itself says the same when called directly with such a workspace.
  const Geometry g = paper_prototype();
  Pose far = g.home;
  far.position_B_mm.z() = 500;
  const InvalidInput direct = expect_invalid([&] {
    StudyOptions o;
    o.samples_per_pose = 1;
    run_tolerance_study(g, workspace_from_poses({g.home, far}), o);
  });
  EXPECT_EQ(direct.pointer(), "/workspace/poses/1");
}

TEST(StudyRequestBadInput, UnreachableGridPoseNamesTheGridAndThePosition) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(0, 400, 200);  // x = 200 mm is already out of reach
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/workspace/grid");
  EXPECT_TRUE(contains(e.value(), "[200,")) << e.value();
  EXPECT_TRUE(contains(e.reason(), "not reachable")) << e.reason();
}

TEST(StudyRequestBadInput, MoreThanABillionSolvesIsRefused) {
  json j = valid_request();
  j["workspace"]["grid"]["x_mm"] = axis(-29.97, 29.97, 0.06);  // 1000 × 1000 poses
  j["workspace"]["grid"]["y_mm"] = axis(-29.97, 29.97, 0.06);
  j["samples_per_pose"] = 1001;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_TRUE(contains(e.reason(), "at most 1e9")) << e.reason();
}

// --- samples, seed, z_reference, threads -------------------------------------------------------------

TEST(StudyRequestBadInput, ZeroSamples) {
  json j = valid_request();
  j["samples_per_pose"] = 0;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "0");
  EXPECT_TRUE(contains(e.reason(), "1000000")) << e.reason();
}

TEST(StudyRequestBadInput, NegativeSamples) {
  json j = valid_request();
  j["samples_per_pose"] = -1;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "-1");
}

TEST(StudyRequestBadInput, TooManySamples) {
  json j = valid_request();
  j["samples_per_pose"] = 1000001;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "1000001");
  EXPECT_TRUE(contains(e.reason(), "1000000")) << e.reason();
}

TEST(StudyRequestBadInput, FractionalSamples) {
  json j = valid_request();
  j["samples_per_pose"] = 2.5;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "2.5");
  EXPECT_TRUE(contains(e.reason(), "integer")) << e.reason();
}

TEST(StudyRequestBadInput, SamplesAsString) {
  json j = valid_request();
  j["samples_per_pose"] = "10";
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
  EXPECT_EQ(e.value(), "\"10\"");
}

TEST(StudyRequestBadInput, NegativeSeed) {
  json j = valid_request();
  j["seed"] = -3;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/seed");
  EXPECT_EQ(e.value(), "-3");
  EXPECT_TRUE(contains(e.reason(), "non-negative")) << e.reason();
}

TEST(StudyRequestBadInput, UnknownZReference) {
  json j = valid_request();
  j["z_reference"] = "median";
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/z_reference");
  EXPECT_EQ(e.value(), "median");
  EXPECT_TRUE(contains(e.reason(), "nominal")) << e.reason();
}

TEST(StudyRequestBadInput, NegativeThreads) {
  json j = valid_request();
  j["threads"] = -1;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/threads");
  EXPECT_EQ(e.value(), "-1");
}

// --- tolerances ------------------------------------------------------------------------------------------

TEST(StudyRequestBadInput, NegativeTolerance) {
  json j = valid_request();
  j["tolerances"]["axis_position_mm"] = -0.1;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/tolerances/axis_position_mm");
  EXPECT_TRUE(contains(e.value(), "-0.1")) << e.value();
  EXPECT_TRUE(contains(e.reason(), ">= 0")) << e.reason();
}

TEST(StudyRequestBadInput, ToleranceOverflowingToInfinityInText) {
  json j = valid_request();
  j["tolerances"]["bar_length_mm"] = 123456.0;  // a marker replaced by 1e400 in the text
  std::string text = j.dump();
  const size_t at = text.find("123456.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "1e400");
  const InvalidInput e = expect_invalid([&] { io::study_request_from_json(io::parse_json_text(text)); });
  EXPECT_EQ(e.pointer(), "/tolerances/bar_length_mm");
}

TEST(StudyRequestBadInput, ToleranceAsString) {
  json j = valid_request();
  j["tolerances"]["bar_length_mm"] = "0.2";
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/tolerances/bar_length_mm");
  EXPECT_EQ(e.value(), "\"0.2\"");
}

TEST(StudyRequestBadInput, UnknownToleranceField) {
  json j = valid_request();
  j["tolerances"]["bar_mm"] = 0.2;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/tolerances/bar_mm");
  EXPECT_TRUE(contains(e.reason(), "bar_length_mm")) << e.reason();
}

TEST(StudyRequestBadInput, MissingTolerances) {
  json j = valid_request();
  j.erase("tolerances");
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/tolerances");
  EXPECT_EQ(e.value(), "missing");
}

// --- the request itself ------------------------------------------------------------------------------

TEST(StudyRequestBadInput, UnknownTopLevelField) {
  json j = valid_request();
  j["sample_per_pose"] = 10;
  const InvalidInput e = request_error(j);
  EXPECT_EQ(e.pointer(), "/sample_per_pose");
  EXPECT_EQ(e.value(), "10");
  EXPECT_TRUE(contains(e.reason(), "samples_per_pose")) << e.reason();
}

TEST(StudyRequestBadInput, RequestNotAnObject) {
  const InvalidInput e = request_error(json::array());
  EXPECT_EQ(e.pointer(), "");
  EXPECT_TRUE(contains(e.reason(), "object")) << e.reason();
}

TEST(StudyJson, PaperTablesCarryTheCoresSetUp) {
  const json t = io::paper_tables_to_json();
  EXPECT_EQ(t["samples_per_pose"], kPaperSamplesPerPose);
  EXPECT_EQ(t["z_reference"], "first_sample");
  EXPECT_EQ(t["preset"], "paper-prototype");
  ASSERT_EQ(t["tables"].size(), kStudySources.size());
  const PaperTable& bar = paper_table(StudySource::bar_length);
  EXPECT_DOUBLE_EQ(t["tables"]["bar_length"]["dx_mm"]["max"].get<double>(), bar.statistics[0].max);
  EXPECT_DOUBLE_EQ(t["tables"]["bar_length"]["rz_deg"]["s"].get<double>(), bar.statistics[5].s);
  EXPECT_DOUBLE_EQ(t["workspace"]["grid"]["z_mm"]["min"].get<double>(),
                   paper_grid(paper_prototype().home.position_B_mm.z()).z.min_mm);
}

TEST(StudyJson, ThreadsAndSamplesAreTheCoresRules) {
  json r = {{"preset", "paper-prototype"},
            {"tolerances", {{"bar_length_mm", 0.2}}},
            {"workspace", {{"poses", {{{"position_mm", {0.0, 0.0, 278.256}}}}}}},
            {"threads", 1025}};
  InvalidInput e = expect_invalid([&] { io::study_request_from_json(r); });
  EXPECT_EQ(e.pointer(), "/threads");
  EXPECT_EQ(e.value(), "1025");
  StudyOptions o;
  o.threads = 1025;  // the core refuses the same value with the same error
  EXPECT_EQ(expect_invalid([&] { validate_study_options(o); }).reason(), e.reason());
  r["threads"] = 2;
  r["samples_per_pose"] = 0;
  e = expect_invalid([&] { io::study_request_from_json(r); });
  EXPECT_EQ(e.pointer(), "/samples_per_pose");
}
