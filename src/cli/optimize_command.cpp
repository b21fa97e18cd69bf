// `hexaglide optimize`: geometry optimization, with before/after tables.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide optimize [--preset NAME | --geometry FILE | --request FILE]\n"
    "                          [--design-space FILE] [--seed S] [--time-limit-s T]\n"
    "                          [--max-evaluations N] [--starts N] [--method slsqp|cobyla]\n"
    "                          [--geometry-out FILE] [--json]\n"
    "\n"
    "Searches the design space for the geometry with the smallest worst-case horizontal pose\n"
    "deviation over the workspace under the tolerances (first-order propagation, exact minimax in\n"
    "epigraph form), subject to the named constraints, by NLopt SLSQP (or COBYLA) from the start\n"
    "geometry and seeded random starts. Then runs the Monte Carlo study of the start and the\n"
    "optimum and a sweep of the footprint limit.\n"
    "Defaults (the paper-prototype preset): symmetric design space, the paper's combined\n"
    "tolerances, x, y in -30..30 mm step 5 about home, constraints as documented in\n"
    "include/hexaglide/io/optimizer_json.hpp.\n"
    "--request FILE: an optimization request JSON (examples/optimization/acceptance.json).\n"
    "--design-space FILE: the request's design_space object ({\"parameterization\", \"variables\"}).\n"
    "--seed, --time-limit-s, --max-evaluations, --starts, --method override the request's search.\n"
    "--geometry-out FILE writes the optimized geometry (loadable with --geometry).\n"
    "Exit status: 0 optimized, 2 bad input, 3 no feasible design found.\n";

std::string fmt(double v, const char* format = "%.4f") {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

void print_tables(const OptimizationRequest& request, const OptimizationResult& r) {
  const DesignReport& s = r.start;
  const DesignReport* o = r.optimum ? &*r.optimum : nullptr;
  std::printf("status: %s (%s): %s\n", to_string(r.status), to_string(r.stop_reason), r.message.c_str());
  std::printf("search: %ld evaluations in %.2f s, %zu starts\n", r.evaluations, r.wall_s, r.starts.size());

  std::printf("\n%-28s %12s %12s   %s\n", "design variable", "start", "optimum", "bounds (free) / fixed");
  for (size_t k = 0; k < request.space.variables.size(); ++k) {
    const DesignVariable& v = request.space.variables[k];
    const std::string bounds = v.free ? "[" + fmt(v.min, "%.4g") + ", " + fmt(v.max, "%.4g") + "]" : "fixed";
    std::printf("%-28s %12s %12s   %s\n", v.name.c_str(), fmt(v.start).c_str(), o ? fmt(o->values[k]).c_str() : "-",
                bounds.c_str());
  }

  std::printf("\n%-44s %10s %10s\n", "", "start", "optimum");
  std::printf("%-44s %10s %10s\n", "objective (first-order worst case), mm", fmt(s.criteria.objective).c_str(),
              o ? fmt(o->criteria.objective).c_str() : "-");
  std::printf("%-44s %10s %10s\n", "first-order worst-case horizontal, mm", fmt(s.criteria.max_horizontal_mm).c_str(),
              o ? fmt(o->criteria.max_horizontal_mm).c_str() : "-");
  std::printf("%-44s %10s %10s\n", "first-order worst-case vertical, mm", fmt(s.criteria.max_vertical_mm).c_str(),
              o ? fmt(o->criteria.max_vertical_mm).c_str() : "-");
  char mc_label[96];
  std::snprintf(mc_label, sizeof mc_label, "Monte Carlo max horizontal (%d/pose), mm", request.study_samples_per_pose);
  std::printf("%-44s %10s %10s", mc_label, s.studied ? fmt(s.monte_carlo_max_horizontal_mm).c_str() : "-",
              o && o->studied ? fmt(o->monte_carlo_max_horizontal_mm).c_str() : "-");
  if (s.studied && o && o->studied && o->monte_carlo_max_horizontal_mm > 0.0) {
    std::printf("   %.2fx lower", s.monte_carlo_max_horizontal_mm / o->monte_carlo_max_horizontal_mm);
  }
  std::printf("\n");

  std::printf("\n%-24s %-22s %10s %-3s %10s %-3s  %s\n", "constraint", "limit", "start", "", "optimum", "",
              "worst at (optimum)");
  for (int k = 0; k < kConstraintKinds; ++k) {
    const ConstraintInfo& info = constraint_info(k);
    const ConstraintValue& a = s.criteria.constraints[k];
    const std::string limit =
        std::string(info.upper ? "<= " : ">= ") + fmt(a.limit, "%.4g") + (a.enabled ? "" : " (off)");
    auto mark = [](const ConstraintValue& v) { return !v.enabled ? "" : !v.satisfied ? "!!" : v.active ? "*" : ""; };
    const ConstraintValue* b = o ? &o->criteria.constraints[k] : nullptr;
    std::printf("%-24s %-22s %10s %-3s %10s %-3s  %s\n", info.name, (std::string(info.limit_name) + " " + limit).c_str(),
                fmt(a.value).c_str(), mark(a), b ? fmt(b->value).c_str() : "-", b ? mark(*b) : "",
                b ? b->where.c_str() : a.where.c_str());
  }
  std::printf("(* active: within 0.1 %% of the limit; !! violated)\n");

  if (s.studied || (o && o->studied)) {
    std::printf("\nMonte Carlo study, %d samples per pose, seed %llu (max, mean, s of the per-pose max |deviation|)\n",
                request.study_samples_per_pose, static_cast<unsigned long long>(request.study_seed));
    std::printf("%-7s %9s %9s %9s   %9s %9s %9s\n", "", "start max", "mean", "s", "opt. max", "mean", "s");
    for (int j = 0; j < 6; ++j) {
      const double k = component_interface_scale(j);
      auto cell = [&](const DesignReport* d, int which) {
        if (!d || !d->studied) return std::string("-");
        const FieldStatistics& f = d->study.statistics[j];
        return fmt((which == 0 ? f.max : which == 1 ? f.mean : f.s) * k);
      };
      std::printf("%-7s %9s %9s %9s   %9s %9s %9s\n", kDeviationComponentNames[j], cell(&s, 0).c_str(), cell(&s, 1).c_str(),
                  cell(&s, 2).c_str(), cell(o, 0).c_str(), cell(o, 1).c_str(), cell(o, 2).c_str());
    }
  }

  if (!r.pareto.empty()) {
    std::printf("\nfootprint sweep (per radius a search from the optimum; \"from R\": the design of radius R)\n");
    std::printf("%16s %9s %14s %14s %16s  %s\n", "footprint_mm", "feasible", "objective_mm", "MC max hor. mm",
                "base radius mm", "active constraints");
    for (const ParetoPoint& p : r.pareto) {
      std::string active;
      for (const std::string& a : p.active_constraints) active += (active.empty() ? "" : ", ") + a;
      if (p.design_from_footprint_radius_mm) active += " (from " + fmt(*p.design_from_footprint_radius_mm, "%.1f") + ")";
      std::printf("%16s %9s %14s %14s %16s  %s\n", fmt(p.footprint_radius_mm, "%.1f").c_str(), p.feasible ? "yes" : "no",
                  p.feasible ? fmt(p.objective_mm).c_str() : "-",
                  p.feasible ? fmt(p.monte_carlo_max_horizontal_mm).c_str() : "-",
                  p.feasible ? fmt(p.base_radius_mm, "%.2f").c_str() : "-", active.c_str());
    }
  }
}

}  // namespace

int optimize_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--request", "--design-space", "--seed", "--time-limit-s",
                             "--max-evaluations", "--starts", "--method", "--geometry-out"},
                       {"--json", "--help"});
  if (print_help_if_asked(args, kHelp)) return 0;
  nlohmann::json request = nlohmann::json::object();
  if (args.has("--request")) {
    if (args.has("--preset") || args.has("--geometry")) throw UsageError{"give --request or --preset/--geometry, not both"};
    request = io::parse_json_text(read_file(args.get("--request")));
    if (!request.is_object()) throw UsageError{"--request " + args.get("--request") + ": not a JSON object"};
  } else if (args.has("--geometry")) {
    if (args.has("--preset")) throw UsageError{"give --geometry or --preset, not both"};
    request["geometry"] = io::parse_json_text(read_file(args.get("--geometry")));
  } else {
    request["preset"] = args.get("--preset", "paper-prototype");
  }
  if (args.has("--design-space")) request["design_space"] = io::parse_json_text(read_file(args.get("--design-space")));
  nlohmann::json& search = request["search"];
  if (search.is_null()) search = nlohmann::json::object();
  if (!search.is_object()) throw UsageError{"the request's search must be an object"};
  if (args.has("--seed")) search["seed"] = args.get_integer("--seed", 1, 0, 9007199254740992LL);
  if (args.has("--starts")) search["starts"] = args.get_integer("--starts", 8, 1, 1000);
  if (args.has("--max-evaluations")) search["max_evaluations"] = args.get_integer("--max-evaluations", 1, 1, 100000000);
  if (args.has("--method")) search["method"] = args.get("--method");
  if (args.has("--time-limit-s")) {
    char* end = nullptr;
    const std::string t = args.get("--time-limit-s");
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError{"--time-limit-s " + t + ": not a number"};
    search["time_limit_s"] = v;
  }
  if (search.empty()) request.erase("search");

  const OptimizationRequest r = io::optimization_request_from_json(request);
  const bool as_json = args.has("--json");
  if (!as_json) {
    std::printf("hexaglide optimize: %s, %s design space (%d of %zu variables free), %s, %d starts, seed %llu\n",
                r.space.start.name.c_str(), to_string(r.space.parameterization), r.space.free_count(),
                r.space.variables.size(), to_string(r.search.method), r.search.starts,
                static_cast<unsigned long long>(r.search.seed));
    std::fflush(stdout);
  }
  const OptimizationResult result = optimize_geometry(r);
  if (as_json) std::puts(io::optimization_result_to_json(r, result).dump(2).c_str());
  else print_tables(r, result);
  if (args.has("--geometry-out") && result.optimum) {
    std::ofstream out(args.get("--geometry-out"), std::ios::binary);
    if (!out) throw UsageError{"cannot write file '" + args.get("--geometry-out") + "'"};
    out << io::geometry_to_json(result.optimum->geometry).dump(2) << "\n";
  }
  if (!result.optimum) {
    std::fprintf(stderr, "hexaglide optimize: %s\n", result.message.c_str());
    return 3;
  }
  return 0;
}

}  // namespace hexaglide::cli
