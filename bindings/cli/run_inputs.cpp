#include "run_inputs.hpp"

#include <charconv>
#include <cstdint>
#include <cstdio>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "model_options.hpp"

namespace footfall::cli {

namespace {

/// The shortest text that reads back as the same double.
std::string exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string point(const Eigen::Vector2d& p) { return exact(p.x()) + "," + exact(p.y()); }

/// A file name as a shell word: quoted unless it is plain.
std::string shell_word(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                      c == '.' || c == '/' || c == '+' || c == ',');
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string{"'\\''"} : std::string(1, c);
  return printable(out + "'");
}

std::string ground(const RunInputs& r) {
  return r.terrain ? "terrain " + quote_name(r.terrain->file) + " (" + r.terrain->hash + ")"
                   : std::string{"flat ground"};
}

}  // namespace

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bits
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

RunInputs run_inputs(const Args& args, const StepModel& model, const std::string& preset) {
  RunInputs r;
  r.preset = preset;
  r.start_W = model.path().points().front();
  r.goal_W = model.path().points().back();
  if (!args.given("terrain")) return r;
  const std::string file = args.str("terrain");
  const StepModelConfig& c = model.config();
  const terrain::SampleOptions s = sample_options(args, c.grid.cell_m, c.robot);
  r.terrain = RunTerrain{file, content_hash(io::read_file(file, "terrain file")), s.cell_m,
                         s.ceiling_clearance_m, std::nullopt};
  if (args.given("max-surface-z")) r.terrain->max_surface_z_m = s.max_surface_z_m;
  return r;
}

std::string resume_command(const std::string& checkpoint, const RunInputs& run) {
  std::string c = "footfall train --resume " + shell_word(checkpoint);
  if (!run.terrain) return c;
  const RunTerrain& t = *run.terrain;
  // The start's yaw only places a goal that is not given; the goal is given here.
  c += " --terrain " + shell_word(t.file) + " --start " + point(run.start_W) + ",0 --goal " +
       point(run.goal_W) + " --cell " + exact(t.cell_m) + " --clearance " + exact(t.clearance_m);
  if (t.max_surface_z_m) c += " --max-surface-z " + exact(*t.max_surface_z_m);
  return c;
}

void check_resume_inputs(const std::string& checkpoint, const RunInputs& saved,
                         const RunInputs& now) {
  const auto differs = [&](const std::string& what) {
    throw Error("checkpoint " + quote_name(checkpoint) + " was trained " + what + "; resume with " +
                resume_command(checkpoint, saved));
  };
  if (saved.terrain.has_value() != now.terrain.has_value())
    differs(
        "on " + ground(saved) + " but " +
        (now.terrain ? "--terrain gives " + ground(now) : std::string{"no --terrain is given"}));
  if (saved.terrain) {
    const RunTerrain &a = *saved.terrain, &b = *now.terrain;
    if (a.hash != b.hash)
      differs("on terrain " + a.hash + " (" + quote_name(a.file) + ") but --terrain gives " +
              b.hash + " (" + quote_name(b.file) + ")");
    if (a.cell_m != b.cell_m)
      differs("with --cell " + exact(a.cell_m) + " but this run has " + exact(b.cell_m));
    if (a.clearance_m != b.clearance_m)
      differs("with --clearance " + exact(a.clearance_m) + " but this run has " +
              exact(b.clearance_m));
    if (a.max_surface_z_m != b.max_surface_z_m)
      differs("with --max-surface-z " +
              (a.max_surface_z_m ? exact(*a.max_surface_z_m) : std::string{"none"}) +
              " but this run has " +
              (b.max_surface_z_m ? exact(*b.max_surface_z_m) : std::string{"none"}));
  }
  if (saved.start_W != now.start_W)
    differs("from the start " + point(saved.start_W) + " but this run starts at " +
            point(now.start_W) + " (--start)");
  if (saved.goal_W != now.goal_W)
    differs("to the goal " + point(saved.goal_W) + " but this run's goal is " + point(now.goal_W) +
            " (--goal)");
}

}  // namespace footfall::cli
