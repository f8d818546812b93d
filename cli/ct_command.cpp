// vakhum ct info|slice|export: the CT datasets of guide chapter II from the
// command line ("no software for visualising medical imaging datasets is
// available from the VAKHUM database"), from a DICOM folder or from one
// NRRD or NIfTI volume file (imaging/volume_file.h). ct fiducials:
// ct_fiducials_command.cpp; ct surface: ct_surface_command.cpp.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "vakhum/imaging/contour_output.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/ct_input.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/imaging/png_writer.h"
#include "vakhum/imaging/reslice.h"
#include "vakhum/imaging/slice_overlay.h"
#include "vakhum/imaging/volume_file.h"
#include "vakhum/imaging/volume_resampling.h"
#include "vakhum/imaging/volume_stacking.h"
#include "vakhum/imaging/window_level.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/io/text_scanner.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum::cli {
namespace {

std::string fixed(double value, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// ct info of a NRRD or NIfTI file: its grid in the CT frame.
void print_volume_info(const std::string& file, VolumeFileFormat format, bool json) {
  const Volume v = read_volume_file(file);
  const double step = v.slices > 1 ? uniform_slice_spacing(v) : 0.0;
  const Eigen::Vector3d last = voxel_position(v, static_cast<double>(v.columns - 1), static_cast<double>(v.rows - 1), v.slices - 1);
  if (json) {
    nlohmann::json direction = nlohmann::json::array();
    for (int c = 0; c < 3; ++c) direction.push_back({v.direction(0, c), v.direction(1, c), v.direction(2, c)});
    nlohmann::json out = {{"file", file},
                          {"format", format == VolumeFileFormat::nrrd ? "nrrd" : "nifti"},
                          {"frame_of_reference_uid", v.frame_of_reference_uid},
                          {"size", {v.columns, v.rows, v.slices}},
                          {"spacing", {v.column_spacing, v.row_spacing, step}},
                          {"origin", {v.origin.x(), v.origin.y(), v.origin.z()}},
                          {"last_voxel", {last.x(), last.y(), last.z()}},
                          {"direction", direction},
                          {"coverage", v.slice_offsets.back()}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::printf("%s: %s volume of %zu x %zu x %zu voxels, %s x %s x %s mm\n", file.c_str(), format == VolumeFileFormat::nrrd ? "NRRD" : "NIfTI-1",
              v.columns, v.rows, v.slices, fixed(v.column_spacing, 3).c_str(), fixed(v.row_spacing, 3).c_str(), fixed(step, 3).c_str());
  std::printf("  voxel (0,0,0) at (%s, %s, %s) mm, the last at (%s, %s, %s) mm; coverage %s mm along the normal\n",
              fixed(v.origin.x(), 2).c_str(), fixed(v.origin.y(), 2).c_str(), fixed(v.origin.z(), 2).c_str(),
              fixed(last.x(), 2).c_str(), fixed(last.y(), 2).c_str(), fixed(last.z(), 2).c_str(),
              fixed(v.slice_offsets.back(), 2).c_str());
}

void print_info(const Globals& globals, const std::string& folder, bool json) {
  if (const auto format = volume_file_format(folder)) {
    print_volume_info(folder, *format, json);
    return;
  }
  const DicomScan scan = scan_dicom(folder, 0, progress_reporter(globals, "scanning " + folder));
  const auto datasets = group_ct_datasets(scan.slices);
  if (json) {
    nlohmann::json out = {{"folder", folder}, {"files", scan.files}, {"images", scan.slices.size()},
                          {"problems", scan.problems}, {"datasets", nlohmann::json::array()}};
    for (const auto& d : datasets) {
      nlohmann::json series_list = nlohmann::json::array();
      for (const auto& s : d.series) {
        const DicomSlice& first = s.slices.front();
        series_list.push_back({{"series_uid", s.series_uid},
                               {"series_number", s.series_number},
                               {"description", s.description},
                               {"slices", s.slices.size()},
                               {"thickness", s.thickness},
                               {"spacing", s.spacing},
                               {"pixel_spacing", {first.row_spacing, first.column_spacing}},
                               {"size", {first.columns, first.rows}},
                               {"z_range", {s.positions.front(), s.positions.back()}},
                               {"tilt_degrees", s.tilt_degrees},
                               {"transfer_syntax", first.transfer_syntax},
                               {"problems", s.problems}});
      }
      const auto stack = stack_slices(d);
      out["datasets"].push_back({{"study_uid", d.study_uid},
                                 {"frame_of_reference_uid", d.frame_of_reference_uid},
                                 {"z_range", {d.first_position, d.last_position}},
                                 {"coverage", d.coverage()},
                                 {"stacked_slices", stack.size()},
                                 {"sequences", series_list},
                                 {"problems", d.problems}});
    }
    std::cout << out.dump(2) << '\n';
    if (datasets.empty()) throw InputError(folder + ": no DICOM CT image found");
    return;
  }
  std::printf("%s: %zu file(s), %zu image(s), %zu dataset(s)\n", folder.c_str(), scan.files, scan.slices.size(),
              datasets.size());
  for (const auto& problem : scan.problems) std::printf("  problem: %s\n", problem.c_str());
  for (std::size_t i = 0; i < datasets.size(); ++i) {
    const CtDataset& d = datasets[i];
    std::printf("dataset %zu: study %s, frame of reference %s\n", i + 1, d.study_uid.c_str(),
                d.frame_of_reference_uid.empty() ? "(none)" : d.frame_of_reference_uid.c_str());
    std::printf("  z %s to %s mm, coverage %s mm (Table 1: at most 1000), %zu slices stacked\n",
                fixed(d.first_position, 2).c_str(), fixed(d.last_position, 2).c_str(), fixed(d.coverage(), 2).c_str(),
                stack_slices(d).size());
    std::printf("  %-7s %-24s %6s %9s %8s %13s %9s  %s\n", "series", "description", "slices", "thick mm", "step mm",
                "pixel mm", "size", "z range mm");
    for (const auto& s : d.series) {
      const DicomSlice& first = s.slices.front();
      const std::string size = std::to_string(first.columns) + "x" + std::to_string(first.rows);
      const std::string pixel = fixed(first.column_spacing, 3) + "x" + fixed(first.row_spacing, 3);
      std::printf("  %-7d %-24.24s %6zu %9s %8s %13s %9s  %s .. %s\n", s.series_number, s.description.c_str(),
                  s.slices.size(), fixed(s.thickness, 2).c_str(), fixed(s.spacing, 2).c_str(), pixel.c_str(),
                  size.c_str(), fixed(s.positions.front(), 2).c_str(), fixed(s.positions.back(), 2).c_str());
    }
    for (const auto& problem : d.problems) std::printf("  problem: %s\n", problem.c_str());
    for (const auto& s : d.series) {
      for (const auto& problem : s.problems) std::printf("  problem: %s\n", problem.c_str());
    }
  }
  if (datasets.empty()) throw InputError(folder + ": no DICOM CT image found");
}

struct SliceOptions {
  std::string folder, output, window = "bone", hu16, svg, csv, slab_mode = "mip";
  std::vector<std::string> plane{"frontal"};  // a name, or 6 or 9 numbers (--plane, comma-separated)
  std::vector<std::string> overlays;
  double at = 0, pixel = 0, slab = 0;
  bool at_given = false;
  std::size_t dataset = 1;
};

// The plane the options ask for; a bad plane is a command-line error.
SlicePlane slice_plane(const SliceOptions& o, const Volume& volume) {
  std::string text;  // as given, for the messages
  for (const std::string& word : o.plane) text += (text.empty() ? "" : ",") + word;
  if (o.plane.size() == 1 && (text == "axial" || text == "frontal" || text == "coronal" || text == "sagittal")) {
    const PlaneKind kind = parse_plane_kind(text);
    return standard_plane(volume, kind, o.at_given ? o.at : centre_coordinate(volume, kind));
  }
  std::vector<double> n(o.plane.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!parse_number(trim(o.plane[i]), n[i])) {
      throw CLI::ValidationError("--plane", "'" + text + "': '" + o.plane[i] + "' is not a number");
    }
  }
  try {
    if (n.size() == 6) {
      const Eigen::Vector3d normal(n[3], n[4], n[5]);
      return oblique_plane(volume, Eigen::Vector3d(n[0], n[1], n[2]) + normal.normalized() * o.at, normal);
    }
    if (n.size() == 9) {
      SlicePlane plane = plane_through(volume, {n[0], n[1], n[2]}, {n[3], n[4], n[5]}, {n[6], n[7], n[8]});
      plane.point += plane.normal() * o.at;
      return plane;
    }
  } catch (const InputError& e) {
    throw CLI::ValidationError("--plane", "'" + text + "': " + e.what());
  }
  throw CLI::ValidationError("--plane", "'" + text + "': expected axial, frontal, sagittal, px,py,pz,nx,ny,nz "
                                        "or three points ax,ay,az,bx,by,bz,cx,cy,cz");
}

void run_slice(const Globals& globals, const SliceOptions& o) {
  // Refused before anything is loaded: the window, and every output (the
  // PNGs, the SVG, the CSV are committed together at the end).
  const Window window = option_value("--window", [&] { return parse_window(o.window); });
  OutputSet outputs;
  const std::filesystem::path png = add_output(outputs, o.output, {.extensions = {".png"}});
  const std::filesystem::path hu16 = o.hu16.empty() ? std::filesystem::path()
                                                    : add_output(outputs, o.hu16, {.extensions = {".png"}});
  const std::filesystem::path svg = o.svg.empty() ? std::filesystem::path()
                                                  : add_output(outputs, o.svg, {.extensions = {".svg"}});
  const std::filesystem::path csv = o.csv.empty() ? std::filesystem::path() : add_output(outputs, o.csv);
  const SlabMode mode = o.slab_mode == "mean" ? SlabMode::mean : SlabMode::mip;
  const Volume volume = load_ct_dataset(globals, o.folder, o.dataset);
  const SlicePlane plane = slice_plane(o, volume);
  const SliceImage image = reslice(volume, plane, {o.pixel, o.slab, mode});
  const auto grey = apply_window(image.hu, window);
  std::vector<SliceContour> contours;
  for (std::size_t i = 0; i < o.overlays.size(); ++i) {
    const TriMesh mesh = read_mesh(o.overlays[i]);
    auto found = slice_contours(image, mesh, std::filesystem::path(o.overlays[i]).filename().string(), overlay_colour(i));
    if (found.empty()) note(globals, "note: " + o.overlays[i] + " does not cross the slice plane");
    contours.insert(contours.end(), std::make_move_iterator(found.begin()), std::make_move_iterator(found.end()));
  }
  if (o.overlays.empty()) {
    write_png_grey8(png, image.width, image.height, grey);
  } else {
    write_png_rgb8(png, image.width, image.height, draw_contours(image.width, image.height, grey, contours));
  }
  if (!o.hu16.empty()) write_png_hu16(hu16, image.width, image.height, image.hu);
  if (!o.svg.empty()) {
    const auto relative = std::filesystem::path(o.output).lexically_relative(std::filesystem::path(o.svg).parent_path());
    write_contours_svg(svg, image, contours, relative.empty() ? o.output : relative.string());
  }
  if (!o.csv.empty()) write_contours_csv(csv, contours);
  outputs.commit();  // every file, or none
  const Eigen::Vector3d n = image.u.cross(image.v);
  note(globals, o.output + ": " + std::to_string(image.width) + " x " + std::to_string(image.height) + " pixels of " +
                    fixed(image.pixel, 3) + " mm; pixel (0,0) at (" + fixed(image.origin.x(), 2) + ", " +
                    fixed(image.origin.y(), 2) + ", " + fixed(image.origin.z(), 2) + ") mm, normal (" +
                    fixed(n.x(), 3) + ", " + fixed(n.y(), 3) + ", " + fixed(n.z(), 3) + ")");
}

struct CtExportOptions {
  std::string folder, output;
  std::vector<double> spacing;  // MM or X,Y,Z (--spacing, comma-separated)
  std::size_t dataset = 1;
};

void run_ct_export(const Globals& globals, const CtExportOptions& o) {
  const std::string name = o.output;
  const bool nifti = name.ends_with(".nii") || name.ends_with(".nii.gz");
  if (!nifti && !name.ends_with(".nrrd")) {
    throw CLI::ValidationError("-o", "'" + name + "': the name must end in .nrrd, .nii or .nii.gz");
  }
  check_output(name);
  Eigen::Vector3d spacing = Eigen::Vector3d::Zero();
  if (!o.spacing.empty()) {
    const std::vector<double>& n = o.spacing;
    if (n.size() == 1) spacing.setConstant(n[0]);
    else if (n.size() == 3) spacing = Eigen::Vector3d(n[0], n[1], n[2]);
    else throw CLI::ValidationError("--spacing", std::to_string(n.size()) + " numbers: expected MM or X,Y,Z");
    if (!(spacing.minCoeff() > 0)) throw CLI::ValidationError("--spacing", "spacing must be positive");
  }
  Volume volume = load_ct_dataset(globals, o.folder, o.dataset);
  if (o.spacing.empty()) {
    if (const auto finest = finest_uniform_spacing(volume)) {
      spacing = *finest;
      note(globals, "note: the slices are not evenly spaced; resampled along the normal every " + fixed(spacing.z(), 3) +
                        " mm (set --spacing to choose)");
    }
  }
  if (spacing.minCoeff() > 0) volume = resample_volume(volume, spacing);
  if (nifti) {
    write_nifti(volume, name);
  } else {
    write_nrrd(volume, name);
  }
  note(globals, name + ": " + std::to_string(volume.columns) + " x " + std::to_string(volume.rows) + " x " +
                    std::to_string(volume.slices) + " voxels");
}

}  // namespace

Volume load_ct_dataset(const Globals& globals, const std::string& folder, std::size_t choice) {
  CtInput input = open_ct(folder, 0, progress_reporter(globals, "scanning " + folder));
  std::size_t index = 0;
  try {
    index = ct_dataset_index(input, choice);
  } catch (const InputError& error) {  // a --dataset that the input does not have
    throw CLI::ValidationError("--dataset", error.what());
  }
  Volume volume = load_ct(input, index, 0, progress_reporter(globals, "loading " + folder));
  for (const std::string& problem : input.notes) note(globals, "note: " + problem);
  return volume;
}

void add_ct_input_options(CLI::App& command, std::string& folder, std::size_t* dataset) {
  command.add_option("folder", folder, "Folder (or zip archive) searched recursively for DICOM files (any name, "
                                       "with or without the Part-10 header), or one volume file: .nrrd, .nii, .nii.gz")
      ->required()
      ->check(existing_input);
  if (dataset != nullptr) {
    command.add_option("--dataset", *dataset, "Which dataset, from 1 as `vakhum ct info` lists them (default 1)")
        ->check(positive_number);
  }
}

namespace {

void add_ct_info_command(CLI::App& ct, const Globals& globals, Action& run) {
  struct InfoOptions {
    std::string folder;
    bool json = false;
  };
  auto o = std::make_shared<InfoOptions>();
  CLI::App* info = ct.add_subcommand(
      "info", "Datasets, sequences (series) and their slice count, thickness, step, pixel spacing, z range and\n"
              "coverage (guide Table 1), with every problem found: files that are not images, duplicate\n"
              "positions, gaps, mixed orientations or grids, gantry tilt, coverage beyond 1000 mm.\n"
              "For a NRRD or NIfTI file: its grid (size, spacing, origin, axes) in the CT frame.\n"
              "Example: vakhum ct info subject006/dicom --json");
  add_ct_input_options(*info, o->folder, nullptr);
  info->add_flag("--json", o->json, "Machine-readable output");
  info->callback([o, &globals, &run] { run = [o, &globals] { print_info(globals, o->folder, o->json); }; });
}

void add_ct_slice_command(CLI::App& ct, const Globals& globals, Action& run) {
  auto s = std::make_shared<SliceOptions>();
  CLI::App* slice = ct.add_subcommand(
      "slice", "A slice of the stacked dataset as a PNG, interpolated trilinearly across the true slice\n"
               "positions (guide Figure 1), with bone contours overlaid: the models are in the CT frame (§3.2).\n"
               "Frontal: head up, patient's right on the left; sagittal: head up, anterior on the left.\n"
               "Example: vakhum ct slice dicom/ --plane frontal --at -120 --window bone --pixel 0.5 \\\n"
               "           --overlay femur_r.stl --svg femur.svg -o frontal.png");
  add_ct_input_options(*slice, s->folder, &s->dataset);
  slice->add_option("--plane", s->plane,
                    "axial, frontal (coronal), sagittal, a point and normal px,py,pz,nx,ny,nz, or three points "
                    "ax,ay,az,bx,by,bz,cx,cy,cz (mm, CT frame); default frontal")
      ->delimiter(',');
  slice->add_option("--at", s->at,
                    "mm, CT frame: z for axial, y for frontal, x for sagittal (default: the volume's centre); for an "
                    "oblique plane, a shift along its normal")
      ->each([s](const std::string&) { s->at_given = true; });
  slice->add_option("-o,--output", s->output, "8-bit PNG (RGB when --overlay is given)")->required();
  slice->add_option("--window", s->window, "Window: " + window_preset_names() + ", or CENTRE,WIDTH in HU (default bone)");
  slice->add_option("--pixel", s->pixel, "Pixel size of the slice, mm (default: the finer in-plane spacing)")
      ->check(positive_number);
  slice->add_option("--slab", s->slab, "Thick slab along the normal, mm (default 0: a thin slice)")
      ->check(non_negative_number);
  slice->add_option("--slab-mode", s->slab_mode, "mip (maximum, default) or mean over the slab")
      ->check(CLI::IsMember({"mip", "mean"}));
  slice->add_option("--overlay", s->overlays, "Bone mesh(es) in the CT frame (STL, SURF, VRML, OBJ, PLY) whose "
                                              "section is drawn, one colour each")
      ->check(existing_input_file);
  slice->add_option("--hu16", s->hu16, "Also a 16-bit PNG of the HU values (stored as HU + 32768)");
  slice->add_option("--svg", s->svg, "Also the contours as SVG over the PNG (pixel coordinates)");
  slice->add_option("--csv", s->csv, "Also the contours as CSV: mesh,contour,closed,point,x,y,z,column,row");
  slice->callback([s, &globals, &run] { run = [s, &globals] { run_slice(globals, *s); }; });
}

void add_ct_export_command(CLI::App& ct, const Globals& globals, Action& run) {
  auto e = std::make_shared<CtExportOptions>();
  CLI::App* export_command = ct.add_subcommand(
      "export", "The stacked dataset as NRRD (3D Slicer) or NIfTI-1 (.nii, .nii.gz), geometry in the CT frame.\n"
                "Unevenly spaced slices (1 mm and 3 mm sequences) are resampled along the normal at the finest\n"
                "step unless --spacing says otherwise. A NRRD or NIfTI input is converted (or resampled).\n"
                "Example: vakhum ct export dicom/ -o subject006.nrrd --spacing 1");
  add_ct_input_options(*export_command, e->folder, &e->dataset);
  export_command->add_option("-o,--output", e->output, "OUT.nrrd, OUT.nii or OUT.nii.gz")->required();
  export_command->add_option("--spacing", e->spacing, "Resample onto a uniform grid: MM (isotropic) or X,Y,Z in mm")
      ->delimiter(',');
  export_command->callback([e, &globals, &run] { run = [e, &globals] { run_ct_export(globals, *e); }; });
}

}  // namespace

void add_ct_commands(CLI::App& app, const Globals& globals, Action& run) {
  CLI::App* ct = app.add_subcommand("ct", "CT datasets in DICOM (or NRRD, NIfTI): sequences stacked in the CT frame "
                                          "(guide chapter II)");
  ct->require_subcommand(1);
  ct->fallthrough();
  add_ct_info_command(*ct, globals, run);
  add_ct_slice_command(*ct, globals, run);
  add_ct_export_command(*ct, globals, run);
  add_ct_surface_command(*ct, globals, run);
  add_ct_fiducials_command(*ct, globals, run);
}

}  // namespace vakhum::cli
