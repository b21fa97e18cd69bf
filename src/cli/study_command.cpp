// `hexaglide study`: the paper's tolerance study (or any study request) with first-order bounds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/study/first_order.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/study_json.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide study [--preset NAME | --geometry FILE]\n"
    "                       [--source bar_length|axis_position|axis_orientation|combined|all]\n"
    "                       [--samples N] [--seed S] [--z-reference nominal|first_sample]\n"
    "                       [--threads N] [--json]\n"
    "       hexaglide study --request FILE [--json]\n"
    "\n"
    "The paper's stochastic tolerance study: on the 13 x 13 grid (x, y in -30..30 mm, step 5) at\n"
    "the home pose, the commanded joints come from the nominal IK, and each of N sampled geometries\n"
    "(ISO 2768-f: bar length +-0.2 mm, axis position +-0.1 mm, axis cone 20 arcmin) is solved by FK.\n"
    "Prints max, mean and s of each component's per-pose max |deviation| beside the paper's Tables\n"
    "3-6 (for the paper-prototype preset) with the relative difference, and the first-order\n"
    "worst-case bound. --request runs a study request JSON (any geometry, tolerances, workspace).\n"
    "Defaults: --source all, --samples 100, --seed 1, --z-reference nominal, --threads 0 (all cores).\n"
    "--z-reference first_sample measures dz against each pose's first sample, as the authors'\n"
    "notebook did (that is how the paper's dz column was computed).\n";

struct SourceRun {
  io::StudyRequest request;
  StudyResult study;
  FirstOrderResult first_order;
  double wall_ms = 0.0;
};

SourceRun run(io::StudyRequest request) {
  SourceRun r;
  const auto t0 = std::chrono::steady_clock::now();
  r.study = run_tolerance_study(request.geometry, request.workspace, request.options);
  const auto t1 = std::chrono::steady_clock::now();
  r.wall_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  r.first_order = first_order_propagation(request.geometry, request.workspace, request.options.tolerances);
  r.request = std::move(request);
  return r;
}

double relative_difference(double ours, double paper) { return paper != 0.0 ? ours / paper - 1.0 : NAN; }

void print_run(const SourceRun& r, const char* heading, const PaperTable* paper) {
  const int poses = static_cast<int>(r.request.workspace.poses.size());
  std::printf("\n== %s\n", heading);
  std::printf("   %d poses x %d samples = %d FK solves in %.1f ms, %d not converged\n", poses,
              r.request.options.samples_per_pose, poses * r.request.options.samples_per_pose, r.wall_ms,
              r.study.total_failed_samples);
  if (paper) {
    std::printf("   %-7s %9s %9s %7s   %9s %9s %7s   %8s %8s   %10s\n", "", "max", "paper", "diff", "mean", "paper",
                "diff", "s", "paper", "1st-order");
  } else {
    std::printf("   %-7s %9s %9s %8s   %10s\n", "", "max", "mean", "s", "1st-order");
  }
  for (int j = 0; j < 6; ++j) {
    const double k = component_interface_scale(j);
    const FieldStatistics& s = r.study.statistics[j];
    const double bound = r.first_order.worst_case_statistics[j].max * k;
    if (paper) {
      const FieldStatistics& p = paper->statistics[j];
      std::printf("   %-7s %9.4f %9.3f %+6.1f%%   %9.4f %9.3f %+6.1f%%   %8.4f %8.3f   %10.4f\n", kDeviationComponentNames[j], s.max * k,
                  p.max, 100.0 * relative_difference(s.max * k, p.max), s.mean * k, p.mean,
                  100.0 * relative_difference(s.mean * k, p.mean), s.s * k, p.s, bound);
    } else {
      std::printf("   %-7s %9.4f %9.4f %8.4f   %10.4f\n", kDeviationComponentNames[j], s.max * k, s.mean * k, s.s * k, bound);
    }
  }
  const FieldStatistics& a = r.first_order.horizontal_amplification_statistics;
  if (a.max > 0.0) {
    std::printf("   first-order horizontal amplification (worst-case horizontal / tolerance): mean %.2f, max %.2f\n",
                a.mean, a.max);
  }
}

nlohmann::json run_json(const SourceRun& r, const PaperTable* paper) {
  nlohmann::json out = io::study_result_to_json(r.request, r.study, &r.first_order);
  out["wall_ms"] = r.wall_ms;
  if (paper) {
    nlohmann::json table = {{"title", paper->title}};
    for (int j = 0; j < 6; ++j) {
      table[kDeviationComponentNames[j]] = {{"max", paper->statistics[j].max}, {"mean", paper->statistics[j].mean},
                         {"s", paper->statistics[j].s}};
    }
    out["paper"] = table;
  }
  return out;
}

}  // namespace

int study_command(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"--preset", "--geometry", "--source", "--samples", "--seed", "--z-reference",
                             "--threads", "--request"},
                       {"--json", "--help"});
  if (print_help_if_asked(args, kHelp)) return 0;
  const bool as_json = args.has("--json");
  if (args.has("--request")) {
    for (const char* other : {"--preset", "--geometry", "--source", "--samples", "--seed", "--z-reference"}) {
      if (args.has(other)) throw UsageError{std::string(other) + " cannot be combined with --request"};
    }
    const SourceRun r = run(io::study_request_from_json(io::parse_json_text(read_file(args.get("--request")))));
    if (as_json) std::puts(run_json(r, nullptr).dump(2).c_str());
    else print_run(r, "study request", nullptr);
    return 0;
  }

  io::StudyRequest base;
  base.geometry = load_geometry(args);
  base.workspace = workspace_from_grid(paper_grid(base.geometry.home.position_B_mm.z()));
  const long long samples = args.get_integer("--samples", 100);
  validate_samples_per_pose(samples, "--samples");  // the core's rule, before narrowing
  base.options.samples_per_pose = static_cast<int>(samples);
  base.options.seed = static_cast<std::uint64_t>(args.get_integer("--seed", 1, 0, 9007199254740992LL));
  base.options.threads = threads_option(args, 0);
  base.options.z_reference = enum_option<ZReference>(args, "--z-reference", "nominal");
  const std::string z = to_string(base.options.z_reference);
  std::vector<StudySource> sources;
  const std::string source = args.get("--source", "all");
  if (source == "all") sources.assign(kStudySources.begin(), kStudySources.end());
  else sources.push_back(study_source_from_string(source, "--source"));
  const bool compare = !args.has("--geometry") && base.geometry.name == "paper-prototype";

  if (!as_json) {
    std::printf("hexaglide study: %s, seed %llu, z reference %s%s\n", base.geometry.name.c_str(),
                static_cast<unsigned long long>(base.options.seed), z.c_str(),
                compare ? "; paper values from Polikarpov et al., Actuators 2025, 14, 446" : "");
  }
  nlohmann::json all = nlohmann::json::object();
  for (StudySource s : sources) {
    io::StudyRequest request = base;
    request.options.tolerances = paper_tolerances(s);
    const SourceRun r = run(std::move(request));
    const PaperTable* paper = compare ? &paper_table(s) : nullptr;
    if (as_json) all[to_string(s)] = run_json(r, paper);
    else print_run(r, paper ? paper->title : to_string(s), paper);
  }
  if (as_json) std::puts(all.dump(2).c_str());
  return 0;
}

}  // namespace hexaglide::cli
