#include "hexaglide/io/recording_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "hexaglide/number_text.hpp"
#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

// Recording assembly's columns (docs/recording-assembly.md): how each stop was averaged.
const char* const kSdColumns[6] = {"x_sd_mm", "y_sd_mm", "z_sd_mm", "rx_sd_deg", "ry_sd_deg", "rz_sd_deg"};

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

std::string where(int line, const std::string& column) {
  return "line " + std::to_string(line) + ", column " + column;
}

std::string shortened(const std::string& s) { return s.size() > 80 ? s.substr(0, 77) + "..." : s; }

bool is_blank(const std::string& s) { return trim(s).empty(); }

// A finite decimal number, the whole cell: digits, sign, point and exponent only.
double parse_number(const std::string& cell, int line, const std::string& column) {
  std::string lower;
  for (char c : cell) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string body = !lower.empty() && (lower[0] == '+' || lower[0] == '-') ? lower.substr(1) : lower;
  if (body.rfind("nan", 0) == 0 || body.rfind("inf", 0) == 0) {
    throw InvalidInput(where(line, column), shortened(cell), "NaN and infinity are not allowed; give a finite number");
  }
  bool digit = false, other = false;
  for (char c : cell) {
    if (c >= '0' && c <= '9') digit = true;
    else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') other = true;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (!digit || other || end != cell.c_str() + cell.size()) {
    throw InvalidInput(where(line, column), shortened(cell), "not a number");
  }
  if (!std::isfinite(v)) {
    throw InvalidInput(where(line, column), shortened(cell), "the number is too large to be finite");
  }
  return v;
}


}  // namespace

Recording recording_from_csv(const std::string& input) {
  std::string text = input;
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte order mark
  std::vector<std::string> lines;
  {
    std::string line;
    std::istringstream in(text);
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
  }
  size_t header_index = 0;
  while (header_index < lines.size() &&
         (is_blank(lines[header_index]) || trim(lines[header_index]).rfind('#', 0) == 0)) {
    ++header_index;
  }
  if (header_index >= lines.size()) {
    throw InvalidInput(where(static_cast<int>(lines.size()) + 1, "1"), "",
                       "no header line: expected column names such as t_s,q1_mm,...,z_mm");
  }
  const int header_line = static_cast<int>(header_index) + 1;
  const std::vector<std::string> names = split(lines[header_index]);
  std::map<std::string, int> column_of;
  for (size_t c = 0; c < names.size(); ++c) {
    if (names[c].empty()) {
      throw InvalidInput(where(header_line, std::to_string(c + 1)), "", "empty column name in the header");
    }
    if (!column_of.emplace(names[c], static_cast<int>(c)).second) {
      throw InvalidInput(where(header_line, names[c]), names[c],
                         "duplicate column: '" + names[c] + "' appears more than once in the header");
    }
  }
  std::vector<std::string> required;
  for (int i = 1; i <= kLegCount; ++i) required.push_back("q" + std::to_string(i) + "_mm");
  required.insert(required.end(), kPoseComponentNames.begin(), kPoseComponentNames.begin() + 3);  // x, y, z
  for (const std::string& r : required) {
    if (!column_of.count(r)) {
      throw InvalidInput(where(header_line, r), "", "missing required column " + r);
    }
  }
  // What each column is: joint i, pose component c, time, or covariate k.
  enum class Kind { joint, pose, time, covariate, dwell, samples, sd };
  struct Column {
    Kind kind;
    int index;
  };
  Recording rec;
  std::vector<Column> columns(names.size());
  for (size_t c = 0; c < names.size(); ++c) {
    const std::string& name = names[c];
    columns[c] = {Kind::covariate, -1};
    for (int i = 0; i < kLegCount; ++i) {
      if (name == "q" + std::to_string(i + 1) + "_mm") columns[c] = {Kind::joint, i};
    }
    for (int p = 0; p < 6; ++p) {
      if (name == kPoseComponentNames[p]) columns[c] = {Kind::pose, p};
    }
    if (name == "t_s") columns[c] = {Kind::time, 0};
    if (name == "dwell_s") columns[c] = {Kind::dwell, 0};
    if (name == "n_samples") columns[c] = {Kind::samples, 0};
    for (int p = 0; p < 6; ++p) {
      if (name == kSdColumns[p]) columns[c] = {Kind::sd, p};
    }
    if (columns[c].kind == Kind::covariate) {
      columns[c].index = static_cast<int>(rec.covariates.size());
      rec.covariates.push_back({name, {}});
    }
  }
  bool measured_column[6] = {false, false, false, false, false, false};
  for (const Column& c : columns) {
    if (c.kind == Kind::pose) measured_column[c.index] = true;
  }
  const bool has_time = column_of.count("t_s") > 0;
  bool averaged = false;
  for (const Column& c : columns) averaged = averaged || c.kind == Kind::dwell || c.kind == Kind::samples || c.kind == Kind::sd;
  int last_data_line = header_line;
  for (size_t l = header_index + 1; l < lines.size(); ++l) {
    if (is_blank(lines[l])) continue;
    const int line = static_cast<int>(l) + 1;
    last_data_line = line;
    if (trim(lines[l]).rfind('#', 0) == 0) {
      throw InvalidInput(where(line, names[0]), shortened(lines[l]),
                         "comment lines are allowed only before the header");
    }
    const std::vector<std::string> cells = split(lines[l]);
    if (cells.size() < names.size()) {
      throw InvalidInput(where(line, names[cells.size()]), shortened(lines[l]),
                         "the row has " + std::to_string(cells.size()) + " cells, the header " +
                             std::to_string(names.size()) + " columns");
    }
    if (cells.size() > names.size()) {
      throw InvalidInput(where(line, std::to_string(names.size() + 1)), shortened(cells[names.size()]),
                         "the row has " + std::to_string(cells.size()) + " cells, the header only " +
                             std::to_string(names.size()) + " columns");
    }
    RecordedStop stop;
    stop.line = line;
    for (int p = 0; p < 6; ++p) stop.measured[p] = measured_column[p];
    double t_s = 0.0;
    StopAveraging averaging;
    averaging.dwell_s = std::nan("");
    for (size_t c = 0; c < cells.size(); ++c) {
      const Column& column = columns[c];
      if (cells[c].empty()) {
        if (column.kind == Kind::pose) {
          stop.measured[column.index] = false;
          continue;
        }
        if (column.kind == Kind::sd || column.kind == Kind::dwell) continue;  // not known for this stop
        throw InvalidInput(where(line, names[c]), "",
                           "empty cell: " + names[c] + " needs a number in every row (only pose cells may be empty)");
      }
      const double v = parse_number(cells[c], line, names[c]);
      switch (column.kind) {
        case Kind::joint: stop.q_mm[column.index] = v; break;
        case Kind::pose: stop.measured_pose[column.index] = column.index < 3 ? v : v * kRadPerDeg; break;
        case Kind::time: t_s = v; break;
        case Kind::covariate: rec.covariates[column.index].values.push_back(v); break;
        case Kind::dwell:
        case Kind::samples:
        case Kind::sd:
          if (v < 0.0) throw InvalidInput(where(line, names[c]), cells[c], names[c] + " cannot be negative");
          if (column.kind == Kind::dwell) averaging.dwell_s = v;
          else if (column.kind == Kind::samples) {
            if (v != std::floor(v) || v > 2e9) {
              throw InvalidInput(where(line, names[c]), cells[c], "n_samples must be a whole number");
            }
            averaging.samples = static_cast<int>(v);
          } else {
            averaging.sd[column.index] = column.index < 3 ? v : v * kRadPerDeg;
            averaging.sd_measured[column.index] = true;
          }
          break;
      }
    }
    if (averaged) rec.averaging.push_back(averaging);
    if (has_time) {
      if (!rec.time_s.empty() && t_s < rec.time_s.back()) {
        throw InvalidInput(where(line, "t_s"), cells[column_of["t_s"]],
                           "t_s decreases: rows must be in the order the machine executed them");
      }
      rec.time_s.push_back(t_s);
    }
    rec.stops.push_back(stop);
  }
  if (rec.stops.size() < static_cast<size_t>(param::count)) {
    throw InvalidInput(where(last_data_line + 1, names[0]), std::to_string(rec.stops.size()) + " rows",
                       "the recording has " + std::to_string(rec.stops.size()) +
                           " data rows; the model has " + std::to_string(param::count) +
                           " geometric parameters, so at least " + std::to_string(param::count) +
                           " rows are needed");
  }
  return rec;
}

std::string recording_to_csv(const Recording& recording, const std::string& comment) {
  std::string out;
  if (!comment.empty()) {
    std::istringstream in(comment);
    std::string line;
    while (std::getline(in, line)) out += "# " + line + "\n";
  }
  bool rotation[3] = {false, false, false};
  for (const RecordedStop& s : recording.stops) {
    for (int c = 0; c < 3; ++c) rotation[c] = rotation[c] || s.measured[3 + c];
  }
  const bool timed = recording.has_time();
  std::string header;
  if (timed) header += "t_s,";
  for (int i = 1; i <= kLegCount; ++i) header += "q" + std::to_string(i) + "_mm,";
  header += "x_mm,y_mm,z_mm";
  for (int c = 0; c < 3; ++c) {
    if (rotation[c]) header += std::string(",") + kPoseComponentNames[3 + c];
  }
  const bool averaged = recording.averaging.size() == recording.stops.size() && !recording.stops.empty();
  if (averaged) {
    header += ",dwell_s,n_samples";
    for (int c = 0; c < 6; ++c) {
      if (c < 3 || rotation[c - 3]) header += std::string(",") + kSdColumns[c];
    }
  }
  for (const Covariate& c : recording.covariates) header += "," + c.name;
  out += header + "\n";
  for (size_t k = 0; k < recording.stops.size(); ++k) {
    const RecordedStop& s = recording.stops[k];
    std::string row;
    if (timed) row += format_number("%.3f", recording.time_s[k]) + ",";
    for (int i = 0; i < kLegCount; ++i) row += format_number("%.6f", s.q_mm[i]) + ",";
    for (int c = 0; c < 3; ++c) row += (s.measured[c] ? format_number("%.6f", s.measured_pose[c]) : "") + (c < 2 ? "," : "");
    for (int c = 0; c < 3; ++c) {
      if (rotation[c]) row += "," + (s.measured[3 + c] ? format_number("%.7f", s.measured_pose[3 + c] / kRadPerDeg) : "");
    }
    if (averaged) {
      const StopAveraging& a = recording.averaging[k];
      row += "," + (std::isfinite(a.dwell_s) ? format_number("%.3f", a.dwell_s) : "") + "," + std::to_string(a.samples);
      for (int c = 0; c < 6; ++c) {
        if (c >= 3 && !rotation[c - 3]) continue;
        row += "," + (a.sd_measured[c] ? format_number(c < 3 ? "%.6f" : "%.7f", c < 3 ? a.sd[c] : a.sd[c] / kRadPerDeg) : "");
      }
    }
    for (const Covariate& c : recording.covariates) row += "," + format_number("%.6g", c.values[k]);
    out += row + "\n";
  }
  return out;
}

}  // namespace hexaglide::io
