// celkit library repair LIB [--frames STEM...] -o OUT; and
// celkit eval repair LIB --truth DIR --frames STEM... [--json]
#include <cstdio>

#include <nlohmann/json.hpp>

#include <celkit/pipeline/evaluate_repair.h>
#include <celkit/pipeline/repair_job.h>

#include "commands.h"
#include "options.h"
#include "progress_bar.h"

namespace celkit::cli {
namespace {

constexpr const char* kAboutRepair =
    "Remake damaged frames of a library (the flagged ones: failed, empty, area_jump, low_confidence; or those "
    "named) as raster inbetweens of the nearest good frame on each side, at their place between them; writes a "
    "library again, with repair.json saying what was remade from what";

constexpr const char* kAboutRepairEval =
    "Treat named frames of a library as damaged, repair them, and score each against its true frame (IoU, PSNR "
    "and SSIM inside the silhouettes), with holding the nearer good frame, the cross-dissolve, the SDF blend and "
    "DIS midpoint warping from the same two good frames in the same run";

struct RepairEvalArguments {
  std::filesystem::path library, truth;
  std::vector<std::string> frames;
  int weave_window = pipeline::kWeaveWindow;
  bool json = false;
};

void run_repair(pipeline::RepairOptions& o) {
  o.progress = terminal_progress("repair");
  const pipeline::RepairSummary s = pipeline::run_repair_job(o);
  std::printf("%zu frames remade from their neighbours, %zu held from the one good side, in %.2f s\n", s.repaired, s.held,
              s.seconds);
  std::printf("library in %s; what was remade from what in %s; look at %s\n", o.output.c_str(),
              (o.output / "repair.json").c_str(), (o.output / "contact_sheet.png").c_str());
}

void run_repair_eval(const RepairEvalArguments& a) {
  const pipeline::RepairComparison c = pipeline::compare_repair(a.library, a.truth, a.frames, {}, a.weave_window);
  if (a.json) return (void)std::printf("%s\n", pipeline::to_json(c).dump().c_str());
  std::printf("%-22s %8s %9s %8s\n", "method", "IoU", "PSNR dB", "SSIM");
  for (const auto& f : c.frames) {
    std::printf("%s, remade from %s and %s at t = %.3g\n", f.stem.c_str(), f.a.c_str(), f.b.c_str(), f.t);
    for (const auto& [method, s] : f.methods) std::printf("  %-20s %8.4f %9.2f %8.4f\n", method.c_str(), s.iou, s.psnr, s.ssim);
  }
  std::printf("mean of %zu frames (celkit's repair took %.2f s)\n", c.frames.size(), c.seconds);
  for (const auto& [method, s] : c.mean) std::printf("  %-20s %8.4f %9.2f %8.4f\n", method.c_str(), s.iou, s.psnr, s.ssim);
}

void add_weave_window(CLI::App* cmd, int& window) {
  cmd->add_option("--weave-window", window,
                  "Good frames on each side of a hole that the line a remade frame is moved onto, off its two keys' "
                  "gate weave, may be fitted to; it starts from the 4 nearest and takes as many more as the motion "
                  "allows (0: left where the keys' blend puts it)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000));
}

}  // namespace

void add_library_repair(CLI::App& library) {
  const auto [cmd, o] = add_command<pipeline::RepairOptions>(library, "repair", kAboutRepair, run_repair);
  cmd->add_option("library", o->library, "The library folder (celkit library build)")->required();
  cmd->add_option("--frames", o->frames, "Stems of the frames to remake (default: the flagged ones)");
  add_weave_window(cmd, o->weave_window);
  add_output_folder(cmd, o->output);
}

void add_repair_eval(CLI::App& eval) {
  const auto [cmd, a] = add_command<RepairEvalArguments>(eval, "repair", kAboutRepairEval, run_repair_eval);
  cmd->add_option("library", a->library, "The library folder")->required();
  cmd->add_option("--truth", a->truth, "Folder of true frames by stem: RGBA cutouts, or masks over the frames' scans")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--frames", a->frames, "Stems of the frames to treat as damaged")->required();
  add_weave_window(cmd, a->weave_window);
  add_json_flag(cmd, a->json);
}

}  // namespace celkit::cli
