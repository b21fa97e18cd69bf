// Command-line options of one subcommand: "--name value" pairs and "--flag" switches.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace hexaglide::cli {

// Thrown for a usage error; main prints it with the subcommand's help hint and exits 2.
struct UsageError {
  std::string message;
};

class Arguments {
 public:
  // valued: options that take a value; flags: options that do not. Anything else is an error.
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
            const std::set<std::string>& flags);
  bool has(const std::string& name) const { return values_.count(name) > 0 || flags_.count(name) > 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  long long get_integer(const std::string& name, long long fallback, long long min, long long max) const;
  // Any integer (the option's range is then the core's validate_* rule, called with the option's name).
  long long get_integer(const std::string& name, long long fallback) const;
  // "a,b,c" → exactly `count` finite numbers.
  std::vector<double> get_numbers(const std::string& name, size_t count) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

std::string read_file(const std::string& path);

// With --help: prints `help` to stdout and returns true (the command then exits 0).
bool print_help_if_asked(const Arguments& args, const char* help);

// --threads N checked by the core's rule (validate_threads; 0: all cores). Throws InvalidInput("--threads", ...).
int threads_option(const Arguments& args, int fallback);

}  // namespace hexaglide::cli

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide::cli {

// The enumerator an option names (by the enum's one name table); throws UsageError otherwise.
template <class E>
E enum_option(const Arguments& args, const std::string& name, const std::string& fallback) {
  const std::string value = args.get(name, fallback);
  if (const std::optional<E> e = enum_from_name<E>(value)) return *e;
  throw UsageError{name + " " + value + ": expected " + enum_choices<E>()};
}

// --geometry FILE (geometry JSON) or --preset NAME; the paper prototype if neither is given.
Geometry load_geometry(const Arguments& args);  // throws UsageError if it cannot be read

}  // namespace hexaglide::cli
