// `hexaglide geometry`: validate a geometry and print its canonical JSON.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/io/geometry_json.hpp"

namespace hexaglide::cli {

int geometry_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry"}, {"--help"});
  if (args.has("--help")) {
    std::fputs(
        "usage: hexaglide geometry [--preset NAME | --geometry FILE]\n"
        "\n"
        "Validates the geometry (finite numbers, unit axes, positive bar lengths, ordered strokes, no\n"
        "duplicate joints, home reachable inside the stroke) and prints it as geometry JSON: a\n"
        "starting point for your own machine. Exit code 2 with the field's JSON pointer if invalid.\n",
        stdout);
    return 0;
  }
  std::puts(io::geometry_to_json(load_geometry(args)).dump(2).c_str());
  return 0;
}

}  // namespace hexaglide::cli
