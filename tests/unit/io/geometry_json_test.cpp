// Tests of hexaglide/io/geometry_json.hpp: every malformed geometry is refused with the pointer of
// the field, the offending value and the reason; a valid geometry round-trips exactly.
#include "hexaglide/io/geometry_json.hpp"

#include <gtest/gtest.h>

#include "invalid_input_check.hpp"

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/json_reader.hpp"

using namespace hexaglide;
using io::json;

namespace {

using test::contains;
using test::expect_invalid;

json preset_json() { return io::geometry_to_json(paper_prototype()); }

InvalidInput geometry_error(const json& document) {
  return expect_invalid([&] { io::geometry_from_json(document); });
}

// Reads the geometry from JSON text, as the CLI and the service do.
InvalidInput geometry_text_error(const std::string& text) {
  return expect_invalid([&] { io::geometry_from_json(io::parse_json_text(text)); });
}

}  // namespace

// --- the valid preset --------------------------------------------------------------------------

TEST(GeometryJson, PresetJsonHasTheDocumentedShape) {
  const json j = preset_json();
  EXPECT_EQ(j.at("name"), "paper-prototype");
  EXPECT_EQ(j.at("ik_branch"), "platform_above_joints");
  ASSERT_EQ(j.at("legs").size(), 6u);
  EXPECT_EQ(j.at("legs")[0].at("bar_length_mm").get<double>(), 236.5);
  EXPECT_EQ(j.at("legs")[0].at("stroke_mm"), json::array({-100.0, 100.0}));
  EXPECT_EQ(j.at("home").at("position_mm")[2].get<double>(), 278.256);
  EXPECT_EQ(j.at("home").at("rotation_deg"), json::array({0.0, 0.0, 0.0}));
}

TEST(GeometryJson, PresetJsonIsAccepted) { EXPECT_NO_THROW(io::geometry_from_json(preset_json())); }

TEST(GeometryJson, NameAndIkBranchAreOptional) {
  json j = preset_json();
  j.erase("name");
  j.erase("ik_branch");
  const Geometry g = io::geometry_from_json(j);
  EXPECT_EQ(g.name, "");
  EXPECT_EQ(g.ik_branch, IkBranch::platform_above_joints);
}

TEST(GeometryJson, HomeRotationDefaultsToZero) {
  json j = preset_json();
  j["home"].erase("rotation_deg");
  const Geometry g = io::geometry_from_json(j);
  EXPECT_EQ(g.home.R_BP, Matrix3::Identity());
}

TEST(GeometryJson, RoundTripOfThePresetPreservesEveryNumberExactly) {
  const Geometry original = paper_prototype();
  for (const bool through_text : {false, true}) {
    SCOPED_TRACE(through_text ? "through text" : "through json value");
    json j = io::geometry_to_json(original);
    if (through_text) j = io::parse_json_text(j.dump());
    const Geometry back = io::geometry_from_json(j);
    EXPECT_EQ(back.name, original.name);
    EXPECT_EQ(back.ik_branch, original.ik_branch);
    EXPECT_EQ(back.home.position_B_mm, original.home.position_B_mm);
    EXPECT_EQ(back.home.R_BP, original.home.R_BP);
    for (int i = 0; i < kLegCount; ++i) {
      SCOPED_TRACE("leg " + std::to_string(i));
      const Leg &a = original.legs[i], &b = back.legs[i];
      EXPECT_EQ(b.base_anchor_B_mm, a.base_anchor_B_mm);
      EXPECT_EQ(b.axis_B, a.axis_B);
      EXPECT_EQ(b.platform_joint_P_mm, a.platform_joint_P_mm);
      EXPECT_EQ(b.bar_length_mm, a.bar_length_mm);
      EXPECT_EQ(b.stroke_min_mm, a.stroke_min_mm);
      EXPECT_EQ(b.stroke_max_mm, a.stroke_max_mm);
    }
    EXPECT_EQ(io::geometry_to_json(back), io::geometry_to_json(original));
  }
}

TEST(GeometryJson, RoundTripPreservesNumbersWithoutShortDecimalForms) {
  // Numbers like 1/3 and a normalised tilted axis need all 17 digits to survive the text form.
  Geometry g = paper_prototype();
  g.name = "awkward";
  g.ik_branch = IkBranch::platform_above_joints;
  for (int i = 0; i < kLegCount; ++i) {
    Leg& leg = g.legs[i];
    leg.base_anchor_B_mm += Vector3(1.0 / 3.0, -0.1 * i / 7.0, 0.1 + 0.2);
    leg.axis_B = Vector3(1e-3 * i, -2e-3 / 3.0, 1.0).normalized();
    leg.platform_joint_P_mm += Vector3(0.1 * i / 9.0, std::sqrt(2.0) * 1e-3, 0.0);
    leg.bar_length_mm = 236.5 + std::sqrt(3.0) * 1e-7;
    leg.stroke_min_mm = -100.0 + 1.0 / 7.0;
    leg.stroke_max_mm = 100.0 - 1.0 / 9.0;
  }
  g.home.position_B_mm = Vector3(0.1, -0.2 / 3.0, 278.256 + 1.0 / 3.0);
  ASSERT_NO_THROW(validate_geometry(g));

  const Geometry back = io::geometry_from_json(io::parse_json_text(io::geometry_to_json(g).dump()));
  EXPECT_EQ(back.name, "awkward");
  EXPECT_EQ(back.home.position_B_mm, g.home.position_B_mm);
  for (int i = 0; i < kLegCount; ++i) {
    SCOPED_TRACE("leg " + std::to_string(i));
    EXPECT_EQ(back.legs[i].base_anchor_B_mm, g.legs[i].base_anchor_B_mm);
    EXPECT_EQ(back.legs[i].axis_B, g.legs[i].axis_B);
    EXPECT_EQ(back.legs[i].platform_joint_P_mm, g.legs[i].platform_joint_P_mm);
    EXPECT_EQ(back.legs[i].bar_length_mm, g.legs[i].bar_length_mm);
    EXPECT_EQ(back.legs[i].stroke_min_mm, g.legs[i].stroke_min_mm);
    EXPECT_EQ(back.legs[i].stroke_max_mm, g.legs[i].stroke_max_mm);
  }
}

TEST(GeometryJson, RotatedHomeRoundTripsToRoundingError) {
  Geometry g = paper_prototype();
  g.home = Pose::from_euler(g.home.position_B_mm, Vector3(0.01, -0.02, 0.03));
  const Geometry back = io::geometry_from_json(io::geometry_to_json(g));
  EXPECT_LT((back.home.R_BP - g.home.R_BP).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(back.home.position_B_mm, g.home.position_B_mm);
}

TEST(GeometryJson, PlatformBelowJointsBranchRoundTrips) {
  json j = preset_json();
  j["ik_branch"] = "platform_below_joints";
  // The prototype's home is only reachable inside the stroke on the other branch, so flip the
  // geometry upside down: joints above the platform.
  for (auto& leg : j["legs"]) leg["base_anchor_mm"][2] = 2.0 * 278.256 - 43.5;
  const Geometry g = io::geometry_from_json(j);
  EXPECT_EQ(g.ik_branch, IkBranch::platform_below_joints);
  EXPECT_EQ(io::geometry_to_json(g).at("ik_branch"), "platform_below_joints");
}

// --- missing fields ------------------------------------------------------------------------------

TEST(GeometryJsonBadInput, MissingHome) {
  json j = preset_json();
  j.erase("home");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home");
  EXPECT_EQ(e.value(), "missing");
  EXPECT_TRUE(contains(e.reason(), "missing")) << e.reason();
}

TEST(GeometryJsonBadInput, MissingHomePosition) {
  json j = preset_json();
  j["home"].erase("position_mm");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/position_mm");
  EXPECT_EQ(e.value(), "missing");
}

TEST(GeometryJsonBadInput, MissingLegs) {
  json j = preset_json();
  j.erase("legs");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs");
  EXPECT_EQ(e.value(), "missing");
  EXPECT_TRUE(contains(e.reason(), "missing")) << e.reason();
}

TEST(GeometryJsonBadInput, MissingBaseAnchor) {
  json j = preset_json();
  j["legs"][3].erase("base_anchor_mm");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/3/base_anchor_mm");
  EXPECT_EQ(e.value(), "missing");
  EXPECT_TRUE(contains(e.reason(), "missing")) << e.reason();
}

TEST(GeometryJsonBadInput, MissingAxis) {
  json j = preset_json();
  j["legs"][0].erase("axis");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/0/axis");
  EXPECT_EQ(e.value(), "missing");
}

TEST(GeometryJsonBadInput, MissingPlatformJoint) {
  json j = preset_json();
  j["legs"][5].erase("platform_joint_mm");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/5/platform_joint_mm");
  EXPECT_EQ(e.value(), "missing");
}

TEST(GeometryJsonBadInput, MissingBarLength) {
  json j = preset_json();
  j["legs"][2].erase("bar_length_mm");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/2/bar_length_mm");
  EXPECT_EQ(e.value(), "missing");
}

TEST(GeometryJsonBadInput, MissingStroke) {
  json j = preset_json();
  j["legs"][1].erase("stroke_mm");
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/1/stroke_mm");
  EXPECT_EQ(e.value(), "missing");
}

// --- wrong types ---------------------------------------------------------------------------------

TEST(GeometryJsonBadInput, DocumentNotAnObject) {
  const InvalidInput e = geometry_error(json::array({1, 2}));
  EXPECT_EQ(e.pointer(), "");
  EXPECT_TRUE(contains(e.reason(), "object")) << e.reason();
}

TEST(GeometryJsonBadInput, BarLengthAsString) {
  json j = preset_json();
  j["legs"][4]["bar_length_mm"] = "236.5";
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/4/bar_length_mm");
  EXPECT_EQ(e.value(), "\"236.5\"");
  EXPECT_TRUE(contains(e.reason(), "number")) << e.reason();
}

TEST(GeometryJsonBadInput, LegsAsObject) {
  json j = preset_json();
  j["legs"] = json{{"0", 1}};
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs");
  EXPECT_TRUE(contains(e.reason(), "array")) << e.reason();
}

TEST(GeometryJsonBadInput, LegAsNumber) {
  json j = preset_json();
  j["legs"][2] = 7;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/2");
  EXPECT_EQ(e.value(), "7");
  EXPECT_TRUE(contains(e.reason(), "object")) << e.reason();
}

TEST(GeometryJsonBadInput, HomeAsArray) {
  json j = preset_json();
  j["home"] = json::array({0, 0, 278.256});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home");
  EXPECT_TRUE(contains(e.reason(), "object")) << e.reason();
}

TEST(GeometryJsonBadInput, AxisElementAsNull) {
  json j = preset_json();
  j["legs"][1]["axis"][2] = nullptr;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/1/axis/2");
  EXPECT_EQ(e.value(), "null");
  EXPECT_TRUE(contains(e.reason(), "number")) << e.reason();
}

TEST(GeometryJsonBadInput, PlatformJointWithTwoElements) {
  json j = preset_json();
  j["legs"][0]["platform_joint_mm"] = json::array({20.0, 95.0});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/0/platform_joint_mm");
  EXPECT_EQ(e.value(), "[20.0,95.0]");
  EXPECT_TRUE(contains(e.reason(), "3")) << e.reason();
}

TEST(GeometryJsonBadInput, StrokeWithThreeElements) {
  json j = preset_json();
  j["legs"][0]["stroke_mm"] = json::array({-100, 0, 100});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/0/stroke_mm");
  EXPECT_TRUE(contains(e.reason(), "2")) << e.reason();
}

TEST(GeometryJsonBadInput, StrokeBoundAsBool) {
  json j = preset_json();
  j["legs"][3]["stroke_mm"][1] = true;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/3/stroke_mm/1");
  EXPECT_EQ(e.value(), "true");
}

TEST(GeometryJsonBadInput, NameAsNumber) {
  json j = preset_json();
  j["name"] = 42;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/name");
  EXPECT_EQ(e.value(), "42");
  EXPECT_TRUE(contains(e.reason(), "string")) << e.reason();
}

// --- non-finite numbers --------------------------------------------------------------------------

TEST(GeometryJsonBadInput, BarLengthOverflowingToInfinityInText) {
  json j = preset_json();
  j["legs"][0]["bar_length_mm"] = 123456.0;  // a marker replaced by 1e400 in the text
  std::string text = j.dump();
  const size_t at = text.find("123456.0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "1e400");
  const InvalidInput e = geometry_text_error(text);
  EXPECT_EQ(e.pointer(), "/legs/0/bar_length_mm");
  EXPECT_TRUE(contains(e.value() + " " + e.reason(), "1e400")) << e.value() << " / " << e.reason();
}

TEST(GeometryJsonBadInput, HomePositionInfiniteInMemory) {
  json j = preset_json();
  j["home"]["position_mm"][1] = -HUGE_VAL;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/position_mm/1");
  EXPECT_TRUE(contains(e.reason(), "finite")) << e.reason();
}

// --- axis ---------------------------------------------------------------------------------------

TEST(GeometryJsonBadInput, ZeroAxis) {
  json j = preset_json();
  j["legs"][1]["axis"] = json::array({0, 0, 0});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/1/axis");
  EXPECT_EQ(e.value(), "[0, 0, 0]");
  EXPECT_TRUE(contains(e.reason(), "zero")) << e.reason();
}

TEST(GeometryJsonBadInput, NonUnitAxis) {
  json j = preset_json();
  j["legs"][4]["axis"] = json::array({0, 0, 2});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/4/axis");
  EXPECT_EQ(e.value(), "[0, 0, 2]");
  EXPECT_TRUE(contains(e.reason(), "unit")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "2")) << e.reason();  // says how long it is
}

TEST(GeometryJsonBadInput, SlightlyNonUnitAxisIsRefusedButRoundingIsNot) {
  json j = preset_json();
  j["legs"][0]["axis"] = json::array({0, 0, 1.0 + 1e-9});
  EXPECT_NO_THROW(io::geometry_from_json(j));
  j["legs"][0]["axis"] = json::array({0, 0, 1.001});
  EXPECT_EQ(geometry_error(j).pointer(), "/legs/0/axis");
}

// --- bar length and stroke -------------------------------------------------------------------------

TEST(GeometryJsonBadInput, NegativeBarLength) {
  json j = preset_json();
  j["legs"][2]["bar_length_mm"] = -5;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/2/bar_length_mm");
  EXPECT_EQ(e.value(), "-5");
  EXPECT_TRUE(contains(e.reason(), "positive")) << e.reason();
}

TEST(GeometryJsonBadInput, ZeroBarLength) {
  json j = preset_json();
  j["legs"][5]["bar_length_mm"] = 0.0;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/5/bar_length_mm");
  EXPECT_EQ(e.value(), "0");
  EXPECT_TRUE(contains(e.reason(), "positive")) << e.reason();
}

TEST(GeometryJsonBadInput, StrokeMinEqualToMax) {
  json j = preset_json();
  j["legs"][3]["stroke_mm"] = json::array({0.0, 0.0});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/3/stroke_mm");
  EXPECT_EQ(e.value(), "[0, 0]");
  EXPECT_TRUE(contains(e.reason(), "min < max")) << e.reason();
}

TEST(GeometryJsonBadInput, StrokeMinAboveMax) {
  json j = preset_json();
  j["legs"][0]["stroke_mm"] = json::array({100.0, -100.0});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/0/stroke_mm");
  EXPECT_EQ(e.value(), "[100, -100]");
  EXPECT_TRUE(contains(e.reason(), "min < max")) << e.reason();
}

// --- duplicates ------------------------------------------------------------------------------------

TEST(GeometryJsonBadInput, DuplicateBaseAnchors) {
  json j = preset_json();
  j["legs"][3]["base_anchor_mm"] = j["legs"][1]["base_anchor_mm"];
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/3/base_anchor_mm");
  EXPECT_EQ(e.value(), "[114.04000000000001, -11.523999999999999, 43.5]");
  EXPECT_TRUE(contains(e.reason(), "duplicate")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "leg 2")) << e.reason();  // legs[1] is the table's leg 2
}

TEST(GeometryJsonBadInput, DuplicatePlatformJoints) {
  json j = preset_json();
  j["legs"][4]["platform_joint_mm"] = j["legs"][2]["platform_joint_mm"];
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/4/platform_joint_mm");
  EXPECT_TRUE(contains(e.value(), "72.27")) << e.value();
  EXPECT_TRUE(contains(e.reason(), "duplicate")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "leg 3")) << e.reason();
}

TEST(GeometryJsonBadInput, TwoIdenticalLegs) {
  json j = preset_json();
  j["legs"][5] = j["legs"][0];
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/5/base_anchor_mm");
  EXPECT_TRUE(contains(e.reason(), "leg 1")) << e.reason();  // legs are numbered from 1 in messages
}

// --- leg count, unknown fields, ik_branch -------------------------------------------------------------

TEST(GeometryJsonBadInput, FiveLegs) {
  json j = preset_json();
  j["legs"].erase(5);
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs");
  EXPECT_TRUE(contains(e.reason(), "6")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "5")) << e.reason();
}

TEST(GeometryJsonBadInput, SevenLegs) {
  json j = preset_json();
  j["legs"].push_back(j["legs"][0]);
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs");
  EXPECT_TRUE(contains(e.reason(), "6")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "7")) << e.reason();
}

TEST(GeometryJsonBadInput, UnknownTopLevelField) {
  json j = preset_json();
  j["elevation_mm"] = 278.256;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/elevation_mm");
  EXPECT_EQ(e.value(), "278.256");
  EXPECT_TRUE(contains(e.reason(), "unknown")) << e.reason();
}

TEST(GeometryJsonBadInput, UnknownLegField) {
  json j = preset_json();
  j["legs"][2]["bar_length"] = 236.5;  // a typo of bar_length_mm
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/legs/2/bar_length");
  EXPECT_TRUE(contains(e.reason(), "unknown")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "bar_length_mm")) << e.reason();
}

TEST(GeometryJsonBadInput, UnknownHomeField) {
  json j = preset_json();
  j["home"]["rotation_rad"] = json::array({0, 0, 0});
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/rotation_rad");
  EXPECT_TRUE(contains(e.reason(), "unknown")) << e.reason();
}

TEST(GeometryJsonBadInput, UnknownFieldWithSlashIsEscaped) {
  json j = preset_json();
  j["a/b"] = 1;
  EXPECT_EQ(geometry_error(j).pointer(), "/a~1b");
}

TEST(GeometryJsonBadInput, UnknownIkBranch) {
  json j = preset_json();
  j["ik_branch"] = "sideways";
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/ik_branch");
  EXPECT_EQ(e.value(), "sideways");
  EXPECT_TRUE(contains(e.reason(), "platform_above_joints")) << e.reason();
}

// --- home pose -----------------------------------------------------------------------------------------

TEST(GeometryJsonBadInput, UnreachableHomeWithShortBars) {
  json j = preset_json();
  for (auto& leg : j["legs"]) leg["bar_length_mm"] = 10.0;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/position_mm");
  EXPECT_TRUE(contains(e.value(), "278.25")) << e.value();
  EXPECT_TRUE(contains(e.reason(), "not reachable")) << e.reason();
  EXPECT_TRUE(contains(e.reason(), "leg 1 has discriminant")) << e.reason();  // the table's leg 1
}

TEST(GeometryJsonBadInput, HomeOutsideTheStroke) {
  json j = preset_json();
  j["legs"][2]["stroke_mm"] = json::array({10.0, 100.0});  // home needs q = 0 on every leg
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/position_mm");
  EXPECT_TRUE(contains(e.reason(), "leg 3 needs q")) << e.reason();  // legs[2] is the table's leg 3
  EXPECT_TRUE(contains(e.reason(), "stroke")) << e.reason();
}

TEST(GeometryJsonBadInput, HomeTooHigh) {
  json j = preset_json();
  j["home"]["position_mm"][2] = 600.0;
  const InvalidInput e = geometry_error(j);
  EXPECT_EQ(e.pointer(), "/home/position_mm");
  EXPECT_TRUE(contains(e.value(), "600")) << e.value();
}

// --- the pointer prefix and geometry_or_preset ---------------------------------------------------------

TEST(GeometryJsonBadInput, PointerPrefixIsPrependedToEveryError) {
  json j = preset_json();
  j["legs"][2]["bar_length_mm"] = -5;
  EXPECT_EQ(expect_invalid([&] { io::geometry_from_json(j, "/geometry"); }).pointer(),
            "/geometry/legs/2/bar_length_mm");
  j = preset_json();
  j["legs"][0].erase("axis");
  EXPECT_EQ(expect_invalid([&] { io::geometry_from_json(j, "/geometry"); }).pointer(), "/geometry/legs/0/axis");
}

TEST(GeometryOrPreset, PresetByName) {
  const Geometry g = io::geometry_or_preset(json{{"preset", "paper-prototype"}});
  EXPECT_EQ(g.name, "paper-prototype");
}

TEST(GeometryOrPreset, InlineGeometry) {
  json g = preset_json();
  g["name"] = "mine";
  EXPECT_EQ(io::geometry_or_preset(json{{"geometry", g}}).name, "mine");
}

TEST(GeometryOrPreset, PresetNotAString) {
  const InvalidInput e = expect_invalid([] { io::geometry_or_preset(json{{"preset", 3}}); });
  EXPECT_EQ(e.pointer(), "/preset");
  EXPECT_EQ(e.value(), "3");
}

// --- pose_from_json ------------------------------------------------------------------------------------

TEST(PoseJson, RoundTripOfAPose) {
  const Pose X = Pose::from_euler(Vector3(1.5, -2.0, 280.0), Vector3(0.01, 0.0, -0.02));
  const Pose back = io::pose_from_json(io::pose_to_json(X), "/p");
  EXPECT_EQ(back.position_B_mm, X.position_B_mm);
  EXPECT_LT((back.R_BP - X.R_BP).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(PoseJson, BadRotationElementNamesIt) {
  const json p = {{"position_mm", {0, 0, 278}}, {"rotation_deg", {0, "1", 0}}};
  const InvalidInput e = expect_invalid([&] { io::pose_from_json(p, "/workspace/poses/4"); });
  EXPECT_EQ(e.pointer(), "/workspace/poses/4/rotation_deg/1");
  EXPECT_EQ(e.value(), "\"1\"");
}

TEST(GeometryJson, PresetListIsTheCoresAndEveryEntryLoads) {
  const json list = io::presets_to_json()["presets"];
  ASSERT_EQ(list.size(), presets().size());
  ASSERT_GE(list.size(), 1u);
  EXPECT_EQ(list[0]["name"], "paper-prototype");
  for (const json& p : list) {
    EXPECT_FALSE(p["description"].get<std::string>().empty());
    EXPECT_EQ(preset_geometry(p["name"].get<std::string>()).name, p["name"].get<std::string>());
  }
  const InvalidInput e = expect_invalid([] { preset_geometry("nope"); });
  EXPECT_EQ(e.pointer(), "/preset");
  EXPECT_TRUE(contains(e.reason(), "paper-prototype"));
}

TEST(GeometryJson, IkBranchNamesComeFromTheEnumTable) {
  Geometry g = paper_prototype();
  g.ik_branch = IkBranch::platform_below_joints;
  EXPECT_EQ(io::geometry_to_json(g)["ik_branch"], "platform_below_joints");
  json j = io::geometry_to_json(paper_prototype());
  j["ik_branch"] = "sideways";
  const InvalidInput e = expect_invalid([&] { io::geometry_from_json(j); });
  EXPECT_EQ(e.pointer(), "/ik_branch");
  EXPECT_EQ(e.reason(), "expected platform_above_joints or platform_below_joints");
}
