// What a file of the repository holds, from its content (see entry_content.h).
#include "vakhum/database/entry_content.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "../io/loadable_module.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/imaging/dicom_header.h"
#include "vakhum/io/ascii_case.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/mesh_io.h"

namespace vakhum {
namespace {

// Text: no NUL and few control bytes in the first 4 KiB.
bool looks_like_text(std::string_view bytes) {
  const std::string_view head = bytes.substr(0, 4096);
  std::size_t control = 0;
  for (const char c : head) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0) return false;
    if (u < 0x09 || (u > 0x0d && u < 0x20)) ++control;
  }
  return control * 100 <= head.size();
}

// The first `count` lines that are not blank, trimmed, for recognising cards.
std::vector<std::string_view> first_lines(std::string_view text, std::size_t count) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size() && lines.size() < count) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.remove_suffix(1);
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

nlohmann::json vector_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// ---- the kinds --------------------------------------------------------------

EntryContent unreadable(std::string kind, std::string format, const std::exception& e) {
  EntryContent content{std::move(kind), std::move(format), nlohmann::json::object(), ""};
  content.problem = std::string("unreadable: ") + e.what();
  return content;
}

EntryContent dicom_content(const std::filesystem::path& path) {
  const DicomSlice slice = read_dicom_header(path);
  EntryContent content{"ct", "dicom", nlohmann::json::object(), ""};
  // The key names of `vakhum ct info --json`'s sequences.
  content.figures = {{"slices", 1},
                     {"size", {slice.columns, slice.rows}},
                     {"pixel_spacing", {slice.row_spacing, slice.column_spacing}},
                     {"thickness", slice.slice_thickness},
                     {"position", vector_json(slice.position)},
                     {"modality", slice.modality},
                     {"series_uid", slice.series_uid},
                     {"series_number", slice.series_number},
                     {"instance_number", slice.instance_number}};
  return content;
}

EntryContent mesh_content(const std::filesystem::path& path, std::string format) {
  const TriMesh mesh = read_mesh(path);
  EntryContent content{"mesh", std::move(format), nlohmann::json::object(), ""};
  // The key names of `vakhum mesh info --json`.
  content.figures = {{"vertices", mesh.vertices.size()}, {"facets", mesh.triangles.size()}, {"bounding_box", nullptr}};
  if (!mesh.vertices.empty()) {
    Eigen::Vector3d low = mesh.vertices.front(), high = low;
    for (const Eigen::Vector3d& v : mesh.vertices) {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    content.figures["bounding_box"] = {{"min", vector_json(low)}, {"max", vector_json(high)}};
  }
  return content;
}

EntryContent pgd_content(std::string_view text, const std::string& name) {
  const Trial trial = parse_pgd(text, name);
  EntryContent content{"pgd", "pgd", nlohmann::json::object(), ""};
  std::size_t frames = 0;
  double interval = 0.0;
  nlohmann::json segments = nlohmann::json::array();
  for (const std::string& segment : trial_segments(trial)) {
    segments.push_back(segment);
    if (const DofRecord* dof = find_dof(trial, segment)) {
      frames = std::max(frames, dof->frame_count());
      if (interval == 0.0) interval = dof->interval;
    }
  }
  // The key names of `vakhum pgd info --json`, and the rate it implies.
  content.figures = {{"frames", frames},
                     {"interval", interval},
                     {"rate_hz", interval > 0.0 ? nlohmann::json(1.0 / interval) : nlohmann::json(nullptr)},
                     {"duration", interval * static_cast<double>(frames > 0 ? frames - 1 : 0)},
                     {"segments", segments}};
  return content;
}

// An FE deck (chapter IV) read whole, with the figures of `vakhum fe info`
// that the catalog keeps, and the FE level of its name.
EntryContent fe_content(const std::filesystem::path& path, FeFormat format, const NameFacts& facts) {
  const FeMesh mesh = read_fe_mesh(path);
  nlohmann::json types = nlohmann::json::object();
  for (const FeElement& element : mesh.elements) {
    auto& count = types[std::string(element_type_name(element.type))];
    count = count.is_null() ? 1 : count.get<std::size_t>() + 1;
  }
  EntryContent content{"fe", std::string(fe_format_name(format)), nlohmann::json::object(), ""};
  content.figures = {{"nodes", mesh.nodes.size()},
                     {"elements", mesh.elements.size()},
                     {"element_types", types},
                     {"materials", mesh.materials.size()}};
  if (facts.level) content.figures["level"] = *facts.level;
  return content;
}

}  // namespace

EntryContent read_entry_content(const std::filesystem::path& path, std::string_view bytes, const NameFacts& facts) {
  const std::string name = path.string();
  const std::string extension = lower_extension(path);
  const bool in_doc = facts.section == "doc";
  const bool in_dicom = facts.section == "vakhum_dicom";

  if (bytes.starts_with("%PDF-")) return {"doc", "pdf", nlohmann::json::object(), ""};

  // DICOM: a Part-10 file, or a bare data set (group 0002 or 0008 first,
  // little endian) as VAKHUM and scanner exports often are, or any binary
  // file of the vakhum_dicom section.
  const bool part10 = bytes.size() >= 132 && bytes.substr(128, 4) == "DICM";
  const bool bare = bytes.size() >= 8 && (bytes.starts_with(std::string_view("\x08\x00", 2)) ||
                                          bytes.starts_with(std::string_view("\x02\x00", 2)));
  const bool text = looks_like_text(bytes);
  if (part10 || (!text && (bare || in_dicom))) {
    try {
      return dicom_content(path);
    } catch (const ModuleError&) {  // no DICOM at all: not a problem of this file
      throw;
    } catch (const std::exception& e) {
      if (part10) return unreadable("ct", "dicom", e);
    }
  }

  // VRML: an H-Anim simulation (chapter I, vakhum_simulation: HANIMsimulation/)
  // or a bone surface.
  if (bytes.starts_with("#VRML") && (bytes.find("Humanoid") != std::string_view::npos ||
                                      bytes.find("TimeSensor") != std::string_view::npos)) {
    return {"simulation", "vrml", nlohmann::json::object(), ""};
  }
  const bool binary_stl = [&] {
    if (bytes.size() < 84) return false;
    const auto* count_bytes = reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
    const std::uint64_t count = count_bytes[0] | (count_bytes[1] << 8) | (count_bytes[2] << 16) |
                                (std::uint64_t{count_bytes[3]} << 24);
    const std::uint64_t size = 84 + count * 50;
    return bytes.size() >= size && bytes.size() - size < 50;
  }();
  std::string mesh_format;
  if (bytes.starts_with("#VRML") || (bytes.starts_with("\x1f\x8b") && extension == ".gz")) mesh_format = "vrml";
  else if (bytes.starts_with("# HyperSurface")) mesh_format = "surf";
  else if (bytes.starts_with("ply\n") || bytes.starts_with("ply\r\n")) mesh_format = "ply";
  else if (binary_stl || (text && first_lines(bytes, 1).size() == 1 && ascii_lower(first_lines(bytes, 1)[0].substr(0, 5)) == "solid")) mesh_format = "stl";
  else if (text && extension == ".obj") mesh_format = "obj";
  if (!mesh_format.empty()) {
    try {
      return mesh_content(path, mesh_format);
    } catch (const std::exception& e) {
      return unreadable("mesh", mesh_format, e);
    }
  }

  if (!text) return {in_doc ? "doc" : "other", "", nlohmann::json::object(), ""};

  // PGD: records that begin with '!' and a section tag (chapter VI).
  const std::vector<std::string_view> lines = first_lines(bytes, 200);
  const bool pgd = std::any_of(lines.begin(), lines.end(), [](std::string_view line) {
    return line.starts_with("!URP") || line.starts_with("!DOF") || line.starts_with("!CAL");
  });
  if (pgd) {
    try {
      return pgd_content(bytes, name);
    } catch (const std::exception& e) {
      return unreadable("pgd", "pgd", e);
    }
  }

  // FE decks: by their first cards, or in the FE section by an FE extension.
  std::optional<FeFormat> fe = fe_format_of_content(bytes);
  if (!fe && facts.section == "vakhum_fem" &&
      std::find(fe_extensions.begin(), fe_extensions.end(), extension) != fe_extensions.end()) {
    fe = fe_format_from_extension(path);
  }
  if (fe) {
    try {
      return fe_content(path, *fe, facts);
    } catch (const std::exception& e) {
      return unreadable("fe", std::string(fe_format_name(*fe)), e);
    }
  }

  // The small text tables of vakhum_landmarks (chapter I): C_low->up
  // (chapter V), Table 3 registrations (§6.4), landmark tables (chapter VII).
  // The name's role is tried first, so that its reader's message is the one
  // kept when none of them reads the file.
  std::array<std::string, 3> order = {"alignment", "registration", "landmarks"};
  if (facts.role) std::stable_partition(order.begin(), order.end(), [&](const std::string& k) { return k == *facts.role; });
  std::string first_error;
  for (const std::string& kind : order) {
    try {
      EntryContent content{kind, "text", nlohmann::json::object(), ""};
      if (kind == "alignment") {
        const Alignment alignment = parse_alignment(bytes, name);
        content.figures = {{"from", alignment.from_frame}, {"to", alignment.to_frame},
                           {"rigid", is_rigid(rigidity(alignment.matrix))}};
      } else if (kind == "registration") {
        const RegistrationTable table = parse_registration_table(bytes, name);
        content.figures = {{"registrations", table.entries.size()}, {"subjects", table_subjects(table)}};
      } else {
        content.figures = {{"landmarks", parse_landmark_table(bytes, name).rows.size()}};
      }
      return content;
    } catch (const std::exception& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  if (facts.role) {
    return {*facts.role, "text", nlohmann::json::object(), "unreadable: " + first_error};
  }
  return {in_doc ? "doc" : "other", "text", nlohmann::json::object(), ""};
}

}  // namespace vakhum
