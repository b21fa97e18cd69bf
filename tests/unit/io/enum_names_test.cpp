// The one-table-per-enum rule: sizes derived from the rows, malformed tables refused at compile time.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hexaglide/design/optimizer.hpp"
#include "hexaglide/enum_names.hpp"
#include "hexaglide/io/kinematics_json.hpp"
#include "hexaglide/kinematics/kinematics.hpp"
#include "hexaglide/motion/trajectory.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide {

enum class Good { a, b, c };
enum class Duplicate { a, b };
enum class Gap { a, b, c };
enum class Unnamed { a, b };
enum class SameName { a, b };

template <>
struct EnumNames<Good> {
  static constexpr EnumName<Good> table[] = {{Good::a, "a"}, {Good::b, "b"}, {Good::c, "c"}};
  static constexpr const char* hint = "(test)";
};
template <>
struct EnumNames<Duplicate> {
  static constexpr EnumName<Duplicate> table[] = {{Duplicate::a, "a"}, {Duplicate::a, "b"}};
  static constexpr const char* hint = "";
};
template <>
struct EnumNames<Gap> {
  static constexpr EnumName<Gap> table[] = {{Gap::a, "a"}, {Gap::c, "c"}};
  static constexpr const char* hint = "";
};
// What a hand-bumped std::array<_, 2> with one row gave: a value-initialized second row.
template <>
struct EnumNames<Unnamed> {
  static constexpr EnumName<Unnamed> table[] = {{Unnamed::a, "a"}, {Unnamed::a, nullptr}};
  static constexpr const char* hint = "";
};
template <>
struct EnumNames<SameName> {
  static constexpr EnumName<SameName> table[] = {{SameName::a, "x"}, {SameName::b, "x"}};
  static constexpr const char* hint = "";
};

static_assert(enum_table_well_formed<Good>());
static_assert(enum_count<Good>() == 3);
static_assert(!enum_table_well_formed<Duplicate>());
static_assert(!enum_table_well_formed<Gap>());
static_assert(!enum_table_well_formed<Unnamed>());
static_assert(!enum_table_well_formed<SameName>());
// The library's own tables (a few; every table is checked wherever enum_name is instantiated).
static_assert(enum_count<IkFailure::Kind>() == 2);
static_assert(enum_count<FkStatus>() == 4);
static_assert(enum_count<StopReason>() == 4);
static_assert(enum_table_well_formed<StudySource>());
static_assert(enum_table_well_formed<MotionStatus>());

TEST(EnumNames, NamesChoicesAndParseErrorComeFromTheTable) {
  EXPECT_STREQ(enum_name(Good::b), "b");
  EXPECT_EQ(enum_choices<Good>(), "a, b or c");
  EXPECT_EQ(parse_enum<Good>("c", "/x"), Good::c);
  try {
    parse_enum<Good>("d", "/x");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.pointer(), "/x");
    EXPECT_NE(std::string(e.what()).find("expected a, b or c (test)"), std::string::npos) << e.what();
  }
}

TEST(EnumNames, IkFailureKindRoundTripsThroughItsTable) {
  for (const auto& row : EnumNames<IkFailure::Kind>::table) {
    EXPECT_STREQ(to_string(row.value), row.name);
    EXPECT_EQ(enum_from_name<IkFailure::Kind>(row.name), row.value);
  }
  EXPECT_STREQ(to_string(IkFailure::Kind::unreachable), "unreachable");
  EXPECT_STREQ(to_string(IkFailure::Kind::stroke_limit), "stroke_limit");
}

TEST(EnumNames, IkResultJsonWritesTheTableName) {
  for (const IkFailure::Kind kind : {IkFailure::Kind::unreachable, IkFailure::Kind::stroke_limit}) {
    IkResult r;
    r.failure = IkFailure{kind, 2};
    EXPECT_EQ(io::ik_result_to_json(r)["failure"]["kind"], to_string(kind));
  }
}

}  // namespace hexaglide
