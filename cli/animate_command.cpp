// vakhum animate: the simulations of vakhum_simulation (guide chapter VI,
// §6.4): a PGD trial's segments or bones in motion, as H-Anim 1.1 VRML97,
// X3D or glTF 2.0 binary (docs/animation.md).
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/skeleton/bake.h"
#include "vakhum/skeleton/bone_registration.h"
#include "vakhum/skeleton/animation_file.h"
#include "vakhum/skeleton/trial_animation.h"

namespace vakhum::cli {
namespace {

namespace fs = std::filesystem;

struct AnimateOptions {
  std::string trial;
  std::string registration;
  std::string subject;
  std::vector<std::string> meshes;
  std::vector<std::string> assign;
  double smooth_hz = 0.0;
  std::string output;
  std::string format = "wrl";
  std::string bake;
  std::string bake_format;
  bool json = false;
  bool mkdir = false;
  bool allow_missing = false;
  bool ground = false;
};

// The output file: -o itself when it names a .wrl/.x3d/.glb file, else
// DIR/HANIMsimulation/<trial>_<seg|bon>[_sm].<format> (the guide's names).
fs::path output_path(const AnimateOptions& o, bool bones) {
  return simulation_output_path(o.output, fs::path(o.trial).stem().string(),
                                bones ? AnimationStyle::bones : AnimationStyle::segments, o.smooth_hz > 0.0, o.format);
}

// The outputs, checked before any input is read (-o FOLDER is made if
// needed, with HANIMsimulation/ inside it; the folders above it, and those
// of a file, only with --mkdir) and committed together at the end.
struct Outputs {
  OutputSet set;
  fs::path animation;        // where the animation is written until commit
  fs::path bake;             // where the bake is written until commit, if asked
  BakeFormat bake_format = BakeFormat::binary_float32;
};

void add_outputs(const AnimateOptions& o, const fs::path& output, Outputs& outputs) {
  if (output != fs::path(o.output)) {  // -o FOLDER: made if its parent exists, as the guide's tree below it
    check_output_dir(o.output, o.mkdir);
    outputs.animation = add_output(outputs.set, output, {.create_parents = true});
  } else {
    outputs.animation =
        add_output(outputs.set, output, {.extensions = animation_extensions, .create_parents = o.mkdir}, true);
  }
  if (o.bake.empty()) return;
  const fs::path bake(o.bake);
  outputs.bake_format = o.bake_format.empty()
                            ? default_bake_format(bake)
                            : option_value("--bake-format", [&] { return parse_bake_format(o.bake_format); });
  const bool vtk = outputs.bake_format == BakeFormat::vtk_series;
  const fs::path folder = bake.has_filename() ? bake : bake.parent_path();
  outputs.bake = add_output(outputs.set, bake,
                            {.create_parents = o.mkdir,
                             .folder = vtk,
                             .folder_marker = vtk ? folder.filename().string() + ".pvd" : std::string()},
                            true);
}

void animate(const AnimateOptions& o, const Globals& globals) {
  const bool bones = !o.meshes.empty();
  if (bones != !o.registration.empty()) throw CLI::ValidationError("--bones and --mesh go together");
  if (!o.bake.empty() && !bones) throw CLI::ValidationError("--bake needs the bones: --bones REGISTRATION --mesh FILES...");
  const BoneAssignment assignment = option_value("--assign", [&] { return parse_bone_assignment(o.assign); });
  const fs::path output = output_path(o, bones);
  Outputs outputs;
  add_outputs(o, output, outputs);

  Trial trial = read_pgd(o.trial);
  // A segment of the humanoid without URP or DOF would be left out, its
  // neighbours drawn around the gap (a foot floating below no shank):
  // refused before any bone is read, unless --allow-missing.
  check_missing_motion(humanoid_segments_without_motion(trial), o.trial, o.allow_missing, globals, "not drawn");
  std::vector<PosedBone> posed;
  if (bones) {
    const RegistrationTable table = read_registration_table(o.registration);
    const std::vector<fs::path> meshes(o.meshes.begin(), o.meshes.end());
    posed = register_bones(table, choose_subject(table, o.subject, o.registration), meshes, assignment,
                           progress_reporter(globals, "animate: reading bones"));
  }
  const TrialAnimation made = trial_animation(std::move(trial), fs::path(o.trial).stem().string(), std::move(posed),
                                              o.smooth_hz);
  for (const PosedBone& bone : made.bones_not_drawn) {  // with --allow-missing: the bones of those segments
    note(globals, "note: bone " + bone.name + " moves with segment " + bone.segment + ": not drawn");
  }
  const Animation& animation = made.animation;

  write_animation_file(animation, made.style, outputs.animation, {.ground = o.ground});
  BakeSummary summary;
  if (!o.bake.empty()) {
    summary = bake_vertices(made.trial, made.bones, outputs.bake, outputs.bake_format, progress_reporter(globals, "animate --bake"));
  }
  outputs.set.commit();  // the animation and the bake, or neither
  note(globals, "wrote " + output.string() + " (" + std::to_string(animation.joints.size()) + " joints, " +
                    std::to_string(animation.frames) + " frames, " + format_rounded(animation.duration(), 6) + " s)");
  if (!o.bake.empty()) {
    note(globals, "baked " + std::to_string(summary.vertices) + " vertices of " + std::to_string(summary.bones) +
                      " bones over " + std::to_string(summary.frames) + " frames into " + o.bake);
  }
  if (o.json) {
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < animation.joints.size(); ++j) {
      const AnimationJoint& joint = animation.joints[j];
      joints.push_back({{"joint", joint.name},
                        {"segment", joint.segment_name},
                        {"pgd_segment", joint.segment_code},
                        {"center_mm", {joint.center.x(), joint.center.y(), joint.center.z()}},
                        {"moves", joint_moves(animation, j)},
                        {"shapes", joint.shapes.size()}});
    }
    std::cout << nlohmann::ordered_json{{"output", output.string()},
                                        {"frames", animation.frames},
                                        {"interval", animation.interval},
                                        {"duration", animation.duration()},
                                        {"smoothed_hz", o.smooth_hz},
                                        {"joints", joints},
                                        {"bake", o.bake}}
                     .dump(2)
              << '\n';
  }
}

}  // namespace

void add_animate_command(CLI::App& app, const Globals& globals, Action& run) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* command = app.add_subcommand(
      "animate",
      "A PGD trial in motion (guide chapter VI, §6.4) as the simulations of vakhum_simulation: the §6.1\n"
      "segments drawn from their landmarks (\"seg\"), or bone models registered by Eq. 9 (\"bon\"), on an\n"
      "H-Anim humanoid (HumanoidRoot > sacroiliac > hips > knees > ankles) whose every segment follows\n"
      "Eq. 4-5. Formats by extension: .wrl H-Anim 1.1 VRML97, .x3d X3D 3.3 (H-Anim), .glb glTF 2.0 binary;\n"
      "all in metres. Given a folder, writes FOLDER/HANIMsimulation/TRIAL_seg.wrl (or _bon, _seg_sm,\n"
      "_bon_sm with --smooth; --format picks the extension). See docs/animation.md.\n"
      "Examples: vakhum animate walking.pgd -o walking_seg.glb\n"
      "          vakhum animate walking.pgd --smooth 6 -o simulation/\n"
      "          vakhum animate walking.pgd --bones table3.txt --subject subject006 --mesh femur_r.stl tibia_r.stl -o out/");
  command->add_option("trial", o->trial, "PGD file")->required()->check(existing_input_file);
  command->add_option("--bones", o->registration, "Registration table (Table 3 layout or TSV) for the --mesh bones");
  command->add_option("--subject", o->subject, "Subject of the registration table (needed when it has several)");
  command->add_option("--mesh", o->meshes, "Bone files (STL, SURF, VRML, OBJ, PLY) in their CT frame")
      ->check(existing_input_file);
  command->add_option("--assign", o->assign, "Segment of a bone file whose name says nothing: FILE=SEGMENT (several: comma-separated)")
      ->delimiter(',');
  command->add_option("--smooth", o->smooth_hz,
                      "Low-pass the kinematics first (order-2 Butterworth forward and backward) at HZ;\n"
                      "--smooth alone: 6 Hz")
      ->expected(0, 1)
      ->default_str("6")
      ->check(positive_number);
  command->add_option("-o,--output", o->output, "Output .wrl, .x3d or .glb file, or a folder")->required();
  command->add_option("--format", o->format, "Extension when -o is a folder")->check(CLI::IsMember({"wrl", "x3d", "glb"}));
  command->add_option("--bake", o->bake,
                      "Also stream every bone vertex at every frame (of the smoothed trial with --smooth) into\n"
                      "OUT.bin (docs/bake-format.md) or a VTK time series");
  command->add_option("--bake-format", o->bake_format,
                      "float32, float64 or int16 (one binary file; int16: half the bytes, within 0.01 mm), vtk\n"
                      "(a folder with a .pvd and a .vtp per frame);\n"
                      "default: vtk for a .pvd or a name without extension, else float32")
      ->check(CLI::IsMember({"float32", "float64", "int16", "vtk"}));
  command->add_flag("--json", o->json, "Print a summary (output, frames, joints and their centres) as JSON");
  command->add_flag("--ground", o->ground,
                    "Add a ground plane under the whole motion (1 mm below the lowest sole, 250 mm beyond the\n"
                    "walk on each side); every file also has a camera from the right side framing the whole motion");
  command->add_flag("--allow-missing", o->allow_missing,
                    "Draw nothing for a segment without a URP or DOF record (nor its bones), with one note per\n"
                    "segment; refused by default (exit 4): its neighbours would be drawn around a gap");
  command->add_flag("--mkdir", o->mkdir,
                    "Create the missing folders of -o and --bake (without it, a missing folder is refused)");
  command->callback([o, &globals, &run] { run = [o, &globals] { animate(*o, globals); }; });
}

}  // namespace vakhum::cli
