// The seed paper's study set-up and published Tables 3–6, to compare reproductions against.
#pragma once

#include <array>
#include <string>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/study/tolerance_study.hpp"

namespace hexaglide {

// The paper's four tolerance sources (Section 2.3) and their ISO 2768-f limits.
enum class StudySource { bar_length, axis_position, axis_orientation, combined };
constexpr std::array<StudySource, 4> kStudySources = {StudySource::bar_length, StudySource::axis_position,
                                                      StudySource::axis_orientation, StudySource::combined};

template <>
struct EnumNames<StudySource> {
  static constexpr EnumName<StudySource> table[] = {
      {StudySource::bar_length, "bar_length"},
      {StudySource::axis_position, "axis_position"},
      {StudySource::axis_orientation, "axis_orientation"},
      {StudySource::combined, "combined"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(StudySource source);
// Throws InvalidInput(pointer, name, ...) for an unknown name.
StudySource study_source_from_string(const std::string& name, const std::string& pointer);

// The paper's study set-up: 100 samples per pose on paper_grid (15 × 15 × 3 about the home),
// dz measured against each pose's first sample as the authors' notebook did.
constexpr int kPaperSamplesPerPose = 100;
constexpr ZReference kPaperZReference = ZReference::first_sample;

// bar length ±0.2 mm, axis position ±0.1 mm per coordinate, axis cone 20 arcmin; combined: all.
Tolerances paper_tolerances(StudySource source);

// Published statistics (max, mean, s) per component, in the paper's units: x, y, z in mm,
// rx, ry, rz in degrees. Polikarpov, Mehmood, Deuse, Actuators 2025, 14, 446, Tables 3–6.
struct PaperTable {
  const char* title;
  std::array<FieldStatistics, 6> statistics;
};
const PaperTable& paper_table(StudySource source);

}  // namespace hexaglide
