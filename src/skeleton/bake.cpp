// Baking bones in motion: guide §6.4 (Eq. 9 already applied, PosedBone)
// then Eq. 4 with Eq. 5 at every frame; layouts in docs/bake-format.md.
// VTK XML formats: "VTK File Formats", VTK User's Guide 11th ed., Kitware,
// 2010, ch. 19 (PolyData .vtp with raw appended data, ParaView .pvd collections).
#include "vakhum/skeleton/bake.h"
#include "vakhum/io/xml_text.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <system_error>

#include "vakhum/io/parallel.h"
#include "vakhum/io/atomic_output.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/kinematics/segment_codes.h"
#include "vakhum/kinematics/segment_motion.h"

namespace vakhum {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the bake formats are little-endian and are written straight from memory");

/// Bytes of position data one block aims at: 1 MiB amortises the hand-over
/// between the threads and the write call, and stays in cache from its
/// computation to the kernel's copy. A small skeleton has several frames a
/// block; a large one's frame is cut into blocks of vertices, so memory
/// stays at two blocks whatever the frame size.
constexpr std::size_t block_target_bytes = std::size_t{1} << 20;

/// The motion (Eq. 5) of each bone's segment at every frame, checked before
/// anything is written.
struct BakePlan {
  std::size_t frames = 0;
  double interval = 0.0;
  std::vector<const std::vector<RigidTransform>*> bone_motion;  ///< per bone, into `motions`
  std::map<std::string, std::vector<RigidTransform>> motions;    ///< per segment
  std::size_t vertices = 0;
  std::size_t triangles = 0;
};

BakePlan plan_bake(const Trial& trial, const std::vector<PosedBone>& bones) {
  if (bones.empty()) throw InputError("bake: no bone to bake");
  BakePlan plan;
  std::string first_segment;
  for (const PosedBone& bone : bones) {
    auto found = plan.motions.find(bone.segment);
    if (found == plan.motions.end()) {
      std::vector<RigidTransform> motions;
      try {
        motions = segment_motions(trial, bone.segment);  // Eq. 5 at every frame
      } catch (const InputError& error) {
        throw InputError("bone " + bone.name + " follows segment " + bone.segment + ": " + error.what());
      }
      const DofRecord& dof = segment_dof(trial, bone.segment);
      if (first_segment.empty()) {
        first_segment = bone.segment;
        plan.frames = dof.frame_count();
        plan.interval = dof.interval;
      } else if (dof.frame_count() != plan.frames || dof.interval != plan.interval) {
        throw InputError("bone " + bone.name + " follows segment " + bone.segment + ", whose DOF record has " +
                         std::to_string(dof.frame_count()) + " frames " + format_shortest(dof.interval) +
                         " s apart; segment " + first_segment + " has " + std::to_string(plan.frames) + " frames " +
                         format_shortest(plan.interval) + " s apart; a bake needs one frame count and interval");
      }
      found = plan.motions.emplace(bone.segment, std::move(motions)).first;
    }
    check_tri_mesh(bone.mesh, "bake: bone " + bone.name);
    plan.vertices += bone.mesh.vertices.size();
    plan.triangles += bone.mesh.triangles.size();
  }
  for (const PosedBone& bone : bones) plan.bone_motion.push_back(&plan.motions.at(bone.segment));
  return plan;
}

/// Eq. 4 for one bone at one frame, p = R q + d, written as T. The sum is
/// evaluated left to right, ((r0 qx + r1 qy) + r2 qz) + d, like a plain
/// matrix product, so that a peer computing it in the same order gets the
/// same bits.
template <typename T>
T* move_vertices(const RigidTransform& m, const Eigen::Vector3d* begin, const Eigen::Vector3d* end, T* out) {
  const Eigen::Matrix3d& r = m.rotation;
  const Eigen::Vector3d& d = m.translation;
  for (const Eigen::Vector3d* v = begin; v != end; ++v) {
    const Eigen::Vector3d& q = *v;
    const double x = q.x(), y = q.y(), z = q.z();
    out[0] = static_cast<T>(r(0, 0) * x + r(0, 1) * y + r(0, 2) * z + d.x());
    out[1] = static_cast<T>(r(1, 0) * x + r(1, 1) * y + r(1, 2) * z + d.y());
    out[2] = static_cast<T>(r(2, 0) * x + r(2, 1) * y + r(2, 2) * z + d.z());
    out += 3;
  }
  return out;
}

/// Calls each(bone, first, last) for the vertices [first, last) of every
/// bone that the skeleton's vertices [first, last) (bone after bone) cover,
/// indices into the bone.
template <typename Each>
void for_vertex_range(const std::vector<PosedBone>& bones, std::size_t first, std::size_t last, const Each& each) {
  std::size_t start = 0;
  for (std::size_t b = 0; b < bones.size() && start < last; ++b) {
    const std::size_t count = bones[b].mesh.vertices.size();
    const std::size_t low = std::max(first, start), high = std::min(last, start + count);
    if (low < high) each(b, low - start, high - start);
    start += count;
  }
}

/// The skeleton's vertices [first, last) at `frame`, into `out` (3 values each).
template <typename T>
void move_range(const std::vector<PosedBone>& bones, const BakePlan& plan, std::size_t frame, std::size_t first,
                std::size_t last, T* out) {
  for_vertex_range(bones, first, last, [&](std::size_t b, std::size_t low, std::size_t high) {
    const Eigen::Vector3d* posed = bones[b].mesh.vertices.data();
    out = move_vertices((*plan.bone_motion[b])[frame], posed + low, posed + high, out);
  });
}

/// All bones at `frame`, bone after bone, into `out` (3 * vertices values).
template <typename T>
void move_frame(const std::vector<PosedBone>& bones, const BakePlan& plan, std::size_t frame, T* out) {
  move_range(bones, plan, frame, 0, plan.vertices, out);
}

template <typename T>
std::string_view as_bytes(const std::vector<T>& values, std::size_t count) {
  return {reinterpret_cast<const char*>(values.data()), count * sizeof(T)};
}

/// Runs compute(block, buffer) for each block of frames in parallel and
/// write(block, buffer) for the blocks in order (parallel_ordered,
/// io/parallel.h); a thread's buffer is reused for its next block once
/// written, so one block per thread is in memory. An exception in either
/// stops both.
template <typename T, typename Compute, typename Write>
void stream_blocks(std::size_t blocks, std::size_t block_values, const Compute& compute, const Write& write) {
  const std::size_t threads = default_thread_count();
  std::vector<std::vector<T>> buffers(threads);
  parallel_ordered(
      blocks, threads,
      [&](std::size_t block, std::size_t thread) {
        buffers[thread].resize(block_values);
        compute(block, buffers[thread]);
      },
      [&](std::size_t block, std::size_t thread) { write(block, buffers[thread]); });
}

/// The int16 layout's quantisation of one bone (docs/bake-format.md): its
/// vertices relative to `centre` (the middle of their bounding box in the
/// reference posture) are within `radius` of it, so every coordinate of
/// R_n (q - centre) is an integer multiple of `scale` = radius / 32767 in
/// [-32767, 32767] after rounding, off by at most scale / 2.
struct QuantisedBone {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double scale = 1.0;  ///< mm per unit
  double max_error = 0.0;  ///< mm: sqrt(3) / 2 * scale, the bound on |decoded - exact| of a vertex
};

std::vector<QuantisedBone> quantise_bones(const std::vector<PosedBone>& bones) {
  std::vector<QuantisedBone> result;
  for (const PosedBone& bone : bones) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (const Eigen::Vector3d& q : bone.mesh.vertices) {
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
    QuantisedBone b;
    b.centre = 0.5 * (low + high);
    double radius = 0.0;
    for (const Eigen::Vector3d& q : bone.mesh.vertices) radius = std::max(radius, (q - b.centre).norm());
    // A hair wider than the farthest vertex, so that rounding in R (q - c)
    // never leaves [-32767, 32767]; 1 um for a bone of one point.
    b.scale = std::max(radius * (1 + 1e-9), 1e-3) / 32767.0;
    b.max_error = 0.5 * std::sqrt(3.0) * b.scale;
    if (b.max_error > bake_int16_max_error) {
      throw InputError("bake int16: bone " + bone.name + " reaches " + format_shortest(radius) +
                       " mm from its centre; at most " + format_shortest(bake_int16_max_radius) +
                       " mm keeps every vertex within " + format_shortest(bake_int16_max_error) +
                       " mm: use float32");
    }
    result.push_back(b);
  }
  return result;
}

/// Eq. 4 for one bone at one frame in the int16 layout: round(R (q - c) / scale)
/// for the vertices [begin, end) into `out`. (The centre's position, R c + d,
/// is stored apart, in float64.)
std::int16_t* quantise_vertices(const RigidTransform& m, const Eigen::Vector3d* begin, const Eigen::Vector3d* end,
                                const QuantisedBone& b, std::int16_t* out) {
  const Eigen::Matrix3d r = m.rotation / b.scale;
  // To the nearest unit (halves away from zero), in [-32767, 32767]; a cast,
  // not a call to lrint.
  const auto unit = [](double v) {
    v = std::clamp(v, -32767.0, 32767.0);
    return static_cast<std::int16_t>(v < 0 ? v - 0.5 : v + 0.5);
  };
  for (const Eigen::Vector3d* v = begin; v != end; ++v) {
    const Eigen::Vector3d& q = *v;
    const double x = q.x() - b.centre.x(), y = q.y() - b.centre.y(), z = q.z() - b.centre.z();
    out[0] = unit(r(0, 0) * x + r(0, 1) * y + r(0, 2) * z);
    out[1] = unit(r(1, 0) * x + r(1, 1) * y + r(1, 2) * z);
    out[2] = unit(r(2, 0) * x + r(2, 1) * y + r(2, 2) * z);
    out += 3;
  }
  return out;
}

std::string binary_header(const std::vector<PosedBone>& bones, const BakePlan& plan, std::string_view dtype,
                          const std::vector<QuantisedBone>& quantised = {}) {
  nlohmann::ordered_json header;
  header["format"] = bake_format_name;
  header["version"] = bake_format_version;
  header["frames"] = plan.frames;
  header["interval"] = plan.interval;
  header["units"] = "mm";
  header["dtype"] = dtype;
  header["layout"] = quantised.empty() ? "frame-major: for each frame, for each bone, vertices x3"
                                       : "frame-major: for each frame, the bones' centres x3 (float64le), then for "
                                         "each bone, vertices x3 (int16le); position = centre + scale * value";
  header["triangles"] = "uint32le after the header: for each bone, triangles x3, 0-based indices into the bone";
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  double max_error = 0.0;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    const PosedBone& bone = bones[b];
    nlohmann::ordered_json entry = {{"name", bone.name},
                                    {"segment", bone.segment},
                                    {"vertices", bone.mesh.vertices.size()},
                                    {"triangles", bone.mesh.triangles.size()}};
    if (!quantised.empty()) {
      entry["scale"] = quantised[b].scale;
      entry["max_error_mm"] = quantised[b].max_error;
      max_error = std::max(max_error, quantised[b].max_error);
    }
    list.push_back(std::move(entry));
  }
  if (!quantised.empty()) header["max_error_mm"] = max_error;
  header["bones"] = std::move(list);
  std::string line = header.dump();
  // Spaces up to a multiple of 64 bytes, '\n' included, so that the
  // triangles (and, when there are none, the frames) start aligned.
  line.append((64 - (line.size() + 1) % 64) % 64, ' ');
  line += '\n';
  return line;
}

/// The binary layouts: the header, the triangles, then frame after frame of
/// `prefix_values` T then 3 T per vertex, computed in blocks by
/// move(frame, first, last, out): the values of the skeleton's vertices
/// [first, last) at `frame`, preceded by the frame's prefix when first is 0.
template <typename T, typename Move>
void bake_binary(const std::vector<PosedBone>& bones, const BakePlan& plan, const std::filesystem::path& out,
                 const std::string& header, std::size_t prefix_values, const Move& move, BakeSummary& summary,
                 const ProgressCallback& progress) {
  AtomicOutput file(out);
  file.write(header);
  std::uint64_t bytes = header.size();
  for (const PosedBone& bone : bones) {
    const auto& triangles = bone.mesh.triangles;
    file.write({reinterpret_cast<const char*>(triangles.data()), triangles.size() * sizeof(triangles[0])});
    bytes += triangles.size() * sizeof(triangles[0]);
  }

  // A block is `per_block` whole frames, or one of `pieces` runs of
  // `piece_vertices` vertices of a frame larger than the target.
  const std::size_t frame_values = prefix_values + 3 * plan.vertices;
  const std::size_t frame_bytes = std::max<std::size_t>(1, frame_values * sizeof(T));
  const std::size_t per_block = std::max<std::size_t>(1, std::min(plan.frames, block_target_bytes / frame_bytes));
  const std::size_t pieces = per_block > 1 ? 1 : (frame_bytes + block_target_bytes - 1) / block_target_bytes;
  const std::size_t piece_vertices = (plan.vertices + pieces - 1) / pieces;
  const std::size_t blocks = pieces > 1 ? plan.frames * pieces : (plan.frames + per_block - 1) / per_block;
  struct Span {
    std::size_t first_frame, frames, first_vertex, last_vertex, values;
  };
  const auto span = [&](std::size_t block) {
    if (pieces == 1) {
      const std::size_t frames = std::min(per_block, plan.frames - block * per_block);
      return Span{block * per_block, frames, 0, plan.vertices, frames * frame_values};
    }
    const std::size_t piece = block % pieces;
    const std::size_t first = std::min(plan.vertices, piece * piece_vertices);
    const std::size_t last = std::min(plan.vertices, first + piece_vertices);
    return Span{block / pieces, 1, first, last, (first == 0 ? prefix_values : 0) + 3 * (last - first)};
  };
  stream_blocks<T>(
      blocks, pieces == 1 ? per_block * frame_values : prefix_values + 3 * piece_vertices,
      [&](std::size_t block, std::vector<T>& buffer) {
        const Span s = span(block);
        for (std::size_t i = 0; i < s.frames; ++i) {
          move(s.first_frame + i, s.first_vertex, s.last_vertex, buffer.data() + i * frame_values);
        }
      },
      [&](std::size_t block, const std::vector<T>& buffer) {
        const Span s = span(block);
        file.write(as_bytes(buffer, s.values));
        bytes += s.values * sizeof(T);
        if (progress && s.last_vertex == plan.vertices) progress(s.first_frame + s.frames, plan.frames);
      });
  file.commit();
  summary.bytes = bytes;
}

template <typename T>
void bake_floats(const std::vector<PosedBone>& bones, const BakePlan& plan, const std::filesystem::path& out,
                 std::string_view dtype, BakeSummary& summary, const ProgressCallback& progress) {
  bake_binary<T>(
      bones, plan, out, binary_header(bones, plan, dtype), 0,
      [&](std::size_t frame, std::size_t first, std::size_t last, T* values) {
        move_range(bones, plan, frame, first, last, values);
      },
      summary, progress);
}

void bake_int16(const std::vector<PosedBone>& bones, const BakePlan& plan, const std::filesystem::path& out,
                BakeSummary& summary, const ProgressCallback& progress) {
  const std::vector<QuantisedBone> quantised = quantise_bones(bones);
  // A frame: the bones' centres, 3 float64 each (12 int16's worth), then 3 int16 per vertex.
  const std::size_t centre_values = 12 * bones.size();
  bake_binary<std::int16_t>(
      bones, plan, out, binary_header(bones, plan, "int16le", quantised), centre_values,
      [&](std::size_t frame, std::size_t first, std::size_t last, std::int16_t* values) {
        if (first == 0) {
          for (std::size_t b = 0; b < bones.size(); ++b) {
            const RigidTransform& m = (*plan.bone_motion[b])[frame];
            const Eigen::Vector3d centre = m.rotation * quantised[b].centre + m.translation;  // Eq. 4 of c
            std::memcpy(values + 12 * b, centre.data(), 3 * sizeof(double));
          }
          values += centre_values;
        }
        for_vertex_range(bones, first, last, [&](std::size_t b, std::size_t low, std::size_t high) {
          const Eigen::Vector3d* posed = bones[b].mesh.vertices.data();
          values = quantise_vertices((*plan.bone_motion[b])[frame], posed + low, posed + high, quantised[b], values);
        });
      },
      summary, progress);
}

// ---- VTK time series -------------------------------------------------------

void append_block(std::string& out, const void* data, std::uint64_t bytes) {
  out.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);  // header_type UInt64
  out.append(static_cast<const char*>(data), bytes);
}

/// Everything of a frame's .vtp before the points' bytes: the XML, then the
/// appended bone ids, connectivity and offsets (the same at every frame),
/// then the points' byte count.
std::string vtp_prefix(const std::vector<PosedBone>& bones, const BakePlan& plan) {
  if (plan.vertices > std::numeric_limits<std::int32_t>::max() ||
      3 * plan.triangles > std::numeric_limits<std::int32_t>::max()) {
    throw InputError("bake: " + std::to_string(plan.vertices) + " vertices and " + std::to_string(plan.triangles) +
                     " triangles do not fit the Int32 arrays of a .vtp frame; use the binary format");
  }
  std::vector<std::int32_t> bone_of(plan.triangles), connectivity, offsets(plan.triangles);
  connectivity.reserve(3 * plan.triangles);
  std::size_t t = 0, first_vertex = 0;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    for (const auto& triangle : bones[b].mesh.triangles) {
      for (std::uint32_t corner : triangle) connectivity.push_back(static_cast<std::int32_t>(first_vertex + corner));
      bone_of[t] = static_cast<std::int32_t>(b);
      offsets[t] = static_cast<std::int32_t>(3 * (t + 1));
      ++t;
    }
    first_vertex += bones[b].mesh.vertices.size();
  }
  const std::uint64_t bone_bytes = 4 * plan.triangles, connectivity_bytes = 12 * plan.triangles;
  const std::uint64_t connectivity_offset = 8 + bone_bytes;
  const std::uint64_t offsets_offset = connectivity_offset + 8 + connectivity_bytes;
  const std::uint64_t points_offset = offsets_offset + 8 + bone_bytes;
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PolyData>\n"
      "    <Piece NumberOfPoints=\"" + std::to_string(plan.vertices) +
      "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" +
      std::to_string(plan.triangles) + "\">\n"
      "      <CellData Scalars=\"bone\">\n"
      "        <DataArray type=\"Int32\" Name=\"bone\" format=\"appended\" offset=\"0\"/>\n"
      "      </CellData>\n"
      "      <Points>\n"
      "        <DataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" +
      std::to_string(points_offset) + "\"/>\n"
      "      </Points>\n"
      "      <Polys>\n"
      "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"" +
      std::to_string(connectivity_offset) + "\"/>\n"
      "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"appended\" offset=\"" +
      std::to_string(offsets_offset) + "\"/>\n"
      "      </Polys>\n"
      "    </Piece>\n"
      "  </PolyData>\n"
      "  <AppendedData encoding=\"raw\">\n   _";
  append_block(xml, bone_of.data(), bone_bytes);
  append_block(xml, connectivity.data(), connectivity_bytes);
  append_block(xml, offsets.data(), bone_bytes);
  const std::uint64_t points_bytes = 12 * plan.vertices;
  xml.append(reinterpret_cast<const char*>(&points_bytes), sizeof points_bytes);
  return xml;
}

std::string frame_file_name(std::size_t frame) {
  std::string digits = std::to_string(frame + 1);
  return "frame_" + std::string(digits.size() < 6 ? 6 - digits.size() : 0, '0') + digits + ".vtp";
}

std::string pvd_collection(const std::vector<PosedBone>& bones, const BakePlan& plan) {
  std::string xml = "<?xml version=\"1.0\"?>\n<!-- vakhum bake: cell data \"bone\" is the index of:";
  for (std::size_t b = 0; b < bones.size(); ++b) {
    xml.append(" ").append(std::to_string(b)).append(" = ").append(xml_escaped(bones[b].name));
    xml.append(" (").append(xml_escaped(bones[b].segment)).append(")");
  }
  xml += " -->\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (std::size_t n = 0; n < plan.frames; ++n) {
    xml.append("    <DataSet timestep=\"").append(format_shortest(static_cast<double>(n) * plan.interval));
    xml.append("\" group=\"\" part=\"0\" file=\"").append(frame_file_name(n)).append("\"/>\n");
  }
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

/// A folder that is removed on destruction unless released.
struct TemporaryFolder {
  std::filesystem::path path;
  ~TemporaryFolder() {
    if (!path.empty()) {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  }
};

void bake_vtk(const std::vector<PosedBone>& bones, const BakePlan& plan, const std::filesystem::path& out,
              BakeSummary& summary, const ProgressCallback& progress) {
  const std::filesystem::path folder = out.filename().empty() ? out.parent_path() : out;
  const std::filesystem::path collection_name = folder.filename().string() + ".pvd";
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::exists(folder / collection_name, error)) {
    throw OutputPathError(folder.string() + ": exists and is not an earlier VTK bake (no " +
                          collection_name.string() + " in it); refusing to replace it");
  }
  std::random_device random;
  TemporaryFolder temporary{folder.string() + "." + std::to_string(random()) + ".tmp"};
  if (!std::filesystem::create_directory(temporary.path, error)) {
    throw std::runtime_error(temporary.path.string() + ": cannot create folder: " + error.message());
  }

  const std::string prefix = vtp_prefix(bones, plan);
  const std::string suffix = "\n  </AppendedData>\n</VTKFile>\n";
  const std::size_t frame_values = 3 * plan.vertices;
  std::atomic<std::uint64_t> bytes = 0;
  stream_blocks<float>(
      plan.frames, frame_values,
      [&](std::size_t frame, std::vector<float>& buffer) {
        move_frame(bones, plan, frame, buffer.data());
        AtomicOutput file(temporary.path / frame_file_name(frame));
        file.write(prefix);
        file.write(as_bytes(buffer, frame_values));
        file.write(suffix);
        file.commit();
        bytes += prefix.size() + frame_values * sizeof(float) + suffix.size();
      },
      [&](std::size_t frame, const std::vector<float>&) {
        if (progress) progress(frame + 1, plan.frames);
      });
  const std::string collection = pvd_collection(bones, plan);
  write_file_atomically(temporary.path / collection_name, collection);
  bytes += collection.size();

  // Into place: an earlier bake is moved aside first and removed after.
  TemporaryFolder previous;
  if (std::filesystem::exists(folder, error)) {
    previous.path = folder.string() + "." + std::to_string(random()) + ".old";
    std::filesystem::rename(folder, previous.path, error);
    if (error) throw std::runtime_error(folder.string() + ": cannot move the earlier bake aside: " + error.message());
  }
  std::filesystem::rename(temporary.path, folder, error);
  if (error) {
    if (!previous.path.empty()) {
      std::error_code ignored;
      std::filesystem::rename(previous.path, folder, ignored);
      previous.path.clear();
    }
    throw std::runtime_error(folder.string() + ": cannot rename the bake folder into place: " + error.message());
  }
  temporary.path.clear();
  summary.bytes = bytes;
}

}  // namespace

BakeFormat parse_bake_format(std::string_view name) {
  if (name == "float32") return BakeFormat::binary_float32;
  if (name == "float64") return BakeFormat::binary_float64;
  if (name == "int16") return BakeFormat::binary_int16;
  if (name == "vtk") return BakeFormat::vtk_series;
  throw InputError("bake format \"" + std::string(name) + "\": expected float32, float64, int16 or vtk");
}

BakeFormat default_bake_format(const std::filesystem::path& out) {
  const std::filesystem::path extension = out.extension();
  return extension == ".pvd" || extension.empty() ? BakeFormat::vtk_series : BakeFormat::binary_float32;
}

BakeSummary bake_vertices(const Trial& trial, const std::vector<PosedBone>& bones, const std::filesystem::path& out,
                          BakeFormat format, const ProgressCallback& progress) {
  const BakePlan plan = plan_bake(trial, bones);
  BakeSummary summary;
  summary.frames = plan.frames;
  summary.interval = plan.interval;
  summary.bones = bones.size();
  summary.vertices = plan.vertices;
  summary.triangles = plan.triangles;
  switch (format) {
    case BakeFormat::binary_float32:
      bake_floats<float>(bones, plan, out, "float32le", summary, progress);
      break;
    case BakeFormat::binary_float64:
      bake_floats<double>(bones, plan, out, "float64le", summary, progress);
      break;
    case BakeFormat::binary_int16:
      bake_int16(bones, plan, out, summary, progress);
      break;
    case BakeFormat::vtk_series:
      bake_vtk(bones, plan, out, summary, progress);
      break;
  }
  return summary;
}

}  // namespace vakhum
