#include "arguments.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/threads.hpp"

namespace hexaglide::cli {

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& flags) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (valued.count(a)) {
      if (i + 1 >= args.size()) throw UsageError{"option " + a + " needs a value"};
      values_[a] = args[++i];
    } else if (flags.count(a)) {
      flags_.insert(a);
    } else {
      throw UsageError{"unknown option '" + a + "'"};
    }
  }
}

std::string Arguments::get(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

long long Arguments::get_integer(const std::string& name, long long fallback, long long min, long long max) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(it->second.c_str(), &end, 10);
  if (errno != 0 || end == it->second.c_str() || *end != '\0' || v < min || v > max) {
    const bool any = min == std::numeric_limits<long long>::min() && max == std::numeric_limits<long long>::max();
    throw UsageError{name + " " + it->second + ": expected an integer" +
                     (any ? "" : " from " + std::to_string(min) + " to " + std::to_string(max))};
  }
  return v;
}

long long Arguments::get_integer(const std::string& name, long long fallback) const {
  return get_integer(name, fallback, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
}

bool print_help_if_asked(const Arguments& args, const char* help) {
  if (!args.has("--help")) return false;
  std::fputs(help, stdout);
  return true;
}

int threads_option(const Arguments& args, int fallback) {
  const long long threads = args.get_integer("--threads", fallback);
  validate_threads(threads, "--threads");
  return static_cast<int>(threads);
}

std::vector<double> Arguments::get_numbers(const std::string& name, size_t count) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw UsageError{"option " + name + " is required"};
  std::vector<double> out;
  std::stringstream in(it->second);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) {
      throw UsageError{name + " " + it->second + ": '" + item + "' is not a finite number"};
    }
    out.push_back(v);
  }
  if (out.size() != count) {
    throw UsageError{name + " " + it->second + ": expected " + std::to_string(count) + " comma-separated numbers"};
  }
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError{"cannot read file '" + path + "'"};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Geometry load_geometry(const Arguments& args) {
  if (args.has("--geometry") && args.has("--preset")) throw UsageError{"give --geometry or --preset, not both"};
  if (args.has("--geometry")) return io::geometry_from_json(io::parse_json_text(read_file(args.get("--geometry"))));
  return preset_geometry(args.get("--preset", "paper-prototype"));
}

}  // namespace hexaglide::cli
