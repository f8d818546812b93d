// VRML97 mesh reader (ISO/IEC 14772-1:1997): the triangles of every Shape
// in the scene graph, in world coordinates.
//
// Grouping nodes walked: Transform (§6.52, M = T C R SR S -SR -C), Group,
// Anchor, Collision, Billboard (as a Group: its rotation depends on the
// viewer), Switch (the whichChoice child), LOD (level 0, the finest),
// Inline (url relative to the including file, recursion refused).
// Geometry: IndexedFaceSet (coord, coordIndex, ccw), Box, Cone, Cylinder,
// Sphere. Instances of the H-Anim 1.1 PROTOs, whose bodies the
// specification fixes, are read as those bodies: Joint and Site as a
// Transform, Segment as a Group, Humanoid as a Transform over its
// humanoidBody (its joints/segments/sites lists only refer to them).
// Every other node is parsed and ignored.
#include <Eigen/Geometry>
#include <cmath>
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "vakhum/io/input_file.h"
#include "vakhum/io/number_format.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/triangulate_polygon.h"
#include "vakhum/surface/vrml.h"
#include "vrml_primitives.h"
#include "vrml_scene.h"

namespace vakhum {
namespace {

/// Most vertices plus face indices (coordIndex entries; primitives: their
/// vertices and triangles) one scene may instantiate: DEF/USE and Inline can
/// multiply a small file without bound. 2^27 is about 3 GiB of mesh at most
/// (24 bytes a vertex, 16 a triangle), 30 times the largest VAKHUM model; it
/// is checked on the scene graph before anything is expanded.
constexpr std::uint64_t max_instanced_elements = std::uint64_t{1} << 27;

/// Coordinate nodes followed one by one in a transform (a Coordinate shared
/// by several face sets under one transform gives its points once); past
/// this many, points are counted for each face set that uses them.
constexpr std::size_t max_tracked_coordinates = 64;

using Matrix = Eigen::Affine3d;

struct LoadedFile {
  std::string name;
  std::unique_ptr<std::string> text;  // the tree's string_views point into it
  std::vector<VrmlNodePtr> roots;
  std::vector<VrmlField::NodeSite> root_sites;
};

// What drawing a node once adds to the mesh, counted on the scene graph,
// where a DEF'd node is one node however often it is USEd: the sizes of the
// nodes a USE shares are counted once and added as often as they are used,
// so that 30 levels that each USE the level below twice cost 30 additions,
// not 2^30 visits.
struct InstancedSize {
  /// Face indices and primitives, and the points of Coordinates drawn under
  /// transforms of their own.
  std::uint64_t elements = 0;
  /// The Coordinates drawn under this node's transform: their points are
  /// added once each, as add_points does (coordinate_offset).
  std::vector<const VrmlNode*> coordinates;
};

bool is_transform(const VrmlNode& node) {
  return node.type == "Transform" || node.type == "Joint" || node.type == "Site" || node.type == "Humanoid";
}

std::uint64_t point_count(const VrmlNode& coordinate) {
  const VrmlField* point = coordinate.field("point");
  return point == nullptr ? 0 : point->numbers.size() / 3;
}

std::uint64_t total_size(const InstancedSize& size) {
  std::uint64_t total = size.elements;
  for (const VrmlNode* coordinate : size.coordinates) total += point_count(*coordinate);
  return total;
}

class SceneBuilder {
 public:
  TriMesh build(const std::filesystem::path& path) {
    const LoadedFile& file = load(path, path.string());
    std::error_code error;
    inlining_.insert(std::filesystem::weakly_canonical(path, error));
    // 1. The size of the whole scene, before anything is expanded.
    InstancedSize scene;
    for (std::size_t i = 0; i < file.roots.size(); ++i) {
      add_size(scene, *file.roots[i], instanced(*file.roots[i], path, file.name, 0), file.root_sites[i], file.name);
    }
    // 2. The expansion.
    for (const VrmlNodePtr& node : file.roots) visit(*node, Matrix::Identity(), path, file.name, 0);
    // A single unnamed Shape is an unlabelled mesh: what write_vrml makes of one.
    if (mesh_.patches.size() == 1 && mesh_.patches.front().name.empty()) {
      mesh_.patches.clear();
      mesh_.triangle_patch.clear();
    }
    return std::move(mesh_);
  }

 private:
  const LoadedFile& load(const std::filesystem::path& path, const std::string& name) {
    std::error_code error;
    const std::filesystem::path key = std::filesystem::weakly_canonical(path, error);
    auto found = files_.find(error ? path : key);
    if (found != files_.end()) return found->second;
    LoadedFile file;
    file.name = name;
    file.text = std::make_unique<std::string>(load_vrml_text(path));
    file.roots = parse_vrml_scene(*file.text, name, &file.root_sites);
    return files_.emplace(error ? path : key, std::move(file)).first->second;
  }

  [[noreturn]] static void fail(const std::string& file, std::size_t line, const std::string& what) {
    throw ParseError(file, line, what);
  }

  static bool bool_field(const VrmlNode& node, std::string_view name, bool fallback) {
    const VrmlField* f = node.field(name);
    if (f == nullptr || f->words.empty()) return fallback;
    return f->words.front() == "TRUE";
  }

  // The first `count` numbers of a field, or `fallback` when absent.
  static Eigen::VectorXd numbers(const VrmlNode& node, std::string_view name, const Eigen::VectorXd& fallback,
                                 const std::string& file) {
    const VrmlField* f = node.field(name);
    if (f == nullptr) return fallback;
    if (f->numbers.size() != static_cast<std::size_t>(fallback.size())) {
      fail(file, f->line, std::string(node.type) + "." + std::string(name) + ": expected " +
                              std::to_string(fallback.size()) + " numbers, found " + std::to_string(f->numbers.size()));
    }
    return Eigen::Map<const Eigen::VectorXd>(f->numbers.data(), fallback.size());
  }

  static Eigen::Vector3d vec3(const VrmlNode& node, std::string_view name, const Eigen::Vector3d& fallback,
                              const std::string& file) {
    return numbers(node, name, fallback, file);
  }

  static double scalar(const VrmlNode& node, std::string_view name, double fallback, const std::string& file) {
    return numbers(node, name, Eigen::VectorXd::Constant(1, fallback), file)(0);
  }

  static Eigen::Matrix3d rotation(const VrmlNode& node, std::string_view name, const std::string& file) {
    const Eigen::Vector4d r = numbers(node, name, Eigen::Vector4d(0, 0, 1, 0), file);
    const Eigen::Vector3d axis = r.head<3>();
    if (r(3) == 0.0 || axis.norm() == 0.0) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(r(3), axis.normalized()).toRotationMatrix();
  }

  // §6.52: P' = T x C x R x SR x S x -SR x -C x P.
  static Matrix transform_matrix(const VrmlNode& node, const std::string& file) {
    const Eigen::Vector3d translation = vec3(node, "translation", Eigen::Vector3d::Zero(), file);
    const Eigen::Vector3d center = vec3(node, "center", Eigen::Vector3d::Zero(), file);
    const Eigen::Vector3d scale = vec3(node, "scale", Eigen::Vector3d::Ones(), file);
    const Eigen::Matrix3d r = rotation(node, "rotation", file);
    const Eigen::Matrix3d sr = rotation(node, "scaleOrientation", file);
    Matrix m = Matrix::Identity();
    m.translate(translation).translate(center);
    m.rotate(r).rotate(sr).scale(scale).rotate(sr.transpose());
    m.translate(-center);
    return m;
  }

  // Adds `child`'s size, drawn at `site`, to `into`; fails at the site when
  // the sum passes max_instanced_elements.
  static void add_size(InstancedSize& into, const VrmlNode& child, const InstancedSize& size,
                       const VrmlField::NodeSite& site, const std::string& file) {
    if (is_transform(child)) {
      into.elements += total_size(size);  // its Coordinates are drawn under another transform
    } else {
      into.elements += size.elements;
      for (const VrmlNode* coordinate : size.coordinates) {
        if (std::find(into.coordinates.begin(), into.coordinates.end(), coordinate) != into.coordinates.end()) continue;
        if (into.coordinates.size() < max_tracked_coordinates) {
          into.coordinates.push_back(coordinate);
        } else {
          into.elements += point_count(*coordinate);
        }
      }
    }
    if (total_size(into) > max_instanced_elements) {
      fail(file, site.line, std::string(site.is_use ? "USE" : "node") + " " + std::string(child.type) +
                                (child.def_name.empty() ? "" : " '" + std::string(child.def_name) + "'") +
                                " brings the scene to more than " + std::to_string(max_instanced_elements) +
                                " vertices and face indices (2^27; DEF/USE or Inline repeated too often)");
    }
  }

  // Adds the sizes of the nodes of `field` of `node`.
  void add_field_sizes(InstancedSize& into, const VrmlNode& node, std::string_view field, const std::filesystem::path& path,
                       const std::string& file, std::size_t depth) {
    if (const VrmlField* f = node.field(field)) {
      for (std::size_t i = 0; i < f->nodes.size(); ++i) {
        add_size(into, *f->nodes[i], instanced(*f->nodes[i], path, file, depth + 1), f->node_sites[i], file);
      }
    }
  }

  // What drawing `node` once adds: visit() without drawing, each node
  // computed once (sizes_).
  const InstancedSize& instanced(const VrmlNode& node, const std::filesystem::path& path, const std::string& file,
                                 std::size_t depth) {
    if (depth > vrml_max_nesting) fail(file, node.line, "scene graph deeper than " + std::to_string(vrml_max_nesting) + " levels");
    if (const auto found = sizes_.find(&node); found != sizes_.end()) return found->second;
    InstancedSize size;
    const std::string_view type = node.type;
    if (type == "Transform" || type == "Joint" || type == "Site" || type == "Group" || type == "Anchor" ||
        type == "Collision" || type == "Billboard" || type == "Segment") {
      add_field_sizes(size, node, "children", path, file, depth);
    } else if (type == "Humanoid") {
      add_field_sizes(size, node, "humanoidBody", path, file, depth);
    } else if (type == "Switch") {
      const double which = scalar(node, "whichChoice", -1.0, file);
      const VrmlField* choice = node.field("choice");
      if (choice != nullptr && which >= 0.0 && which < static_cast<double>(choice->nodes.size())) {
        const auto i = static_cast<std::size_t>(which);
        add_size(size, *choice->nodes[i], instanced(*choice->nodes[i], path, file, depth + 1), choice->node_sites[i], file);
      }
    } else if (type == "LOD") {
      const VrmlField* level = node.field("level");
      if (level != nullptr && !level->nodes.empty()) {
        add_size(size, *level->nodes.front(), instanced(*level->nodes.front(), path, file, depth + 1), level->node_sites.front(), file);
      }
    } else if (type == "Inline") {
      if (const auto target = inline_target(node, path, file)) {
        const std::filesystem::path canonical = enter_inline(node, *target, file);
        const LoadedFile& inlined = load(target->resolved, target->resolved.string());
        for (std::size_t i = 0; i < inlined.roots.size(); ++i) {
          add_size(size, *inlined.roots[i], instanced(*inlined.roots[i], target->resolved, inlined.name, depth + 1),
                   inlined.root_sites[i], inlined.name);
        }
        inlining_.erase(canonical);
      }
    } else if (type == "Shape") {
      const VrmlField* geometry = node.field("geometry");
      if (geometry != nullptr && !geometry->nodes.empty()) {
        const VrmlNode& g = *geometry->nodes.front();
        if (g.type == "IndexedFaceSet") {
          const VrmlField* coord = g.field("coord");
          const VrmlField* index = g.field("coordIndex");
          if (coord != nullptr && !coord->nodes.empty() && index != nullptr) {
            size.elements += index->numbers.size();
            if (coord->nodes.front()->type == "Coordinate") size.coordinates.push_back(coord->nodes.front().get());
          }
        } else if (g.type == "Box" || g.type == "Cone" || g.type == "Cylinder" || g.type == "Sphere") {
          const PrimitiveMesh piece = primitive(g, file);
          size.elements += piece.points.size() + piece.triangles.size();
        }
      }
      if (total_size(size) > max_instanced_elements) {
        fail(file, node.line, "Shape of more than " + std::to_string(max_instanced_elements) + " vertices and face indices");
      }
    }
    return sizes_.emplace(&node, std::move(size)).first->second;
  }

  void visit_children(const VrmlNode& node, std::string_view field, const Matrix& m,
                      const std::filesystem::path& path, const std::string& file, std::size_t depth) {
    if (const VrmlField* f = node.field(field)) {
      for (const VrmlNodePtr& child : f->nodes) visit(*child, m, path, file, depth + 1);
    }
  }

  void visit(const VrmlNode& node, const Matrix& m, const std::filesystem::path& path, const std::string& file,
             std::size_t depth) {
    if (depth > vrml_max_nesting) fail(file, node.line, "scene graph deeper than " + std::to_string(vrml_max_nesting) + " levels");
    const std::string_view type = node.type;
    if (type == "Transform" || type == "Joint" || type == "Site") {
      visit_children(node, "children", m * transform_matrix(node, file), path, file, depth);
    } else if (type == "Humanoid") {
      visit_children(node, "humanoidBody", m * transform_matrix(node, file), path, file, depth);
    } else if (type == "Group" || type == "Anchor" || type == "Collision" || type == "Billboard" ||
               type == "Segment") {
      visit_children(node, "children", m, path, file, depth);
    } else if (type == "Switch") {
      const double which = scalar(node, "whichChoice", -1.0, file);
      const VrmlField* choice = node.field("choice");
      if (choice != nullptr && which >= 0.0 && which < static_cast<double>(choice->nodes.size())) {
        visit(*choice->nodes[static_cast<std::size_t>(which)], m, path, file, depth + 1);
      }
    } else if (type == "LOD") {
      const VrmlField* level = node.field("level");
      if (level != nullptr && !level->nodes.empty()) visit(*level->nodes.front(), m, path, file, depth + 1);
    } else if (type == "Inline") {
      visit_inline(node, m, path, file, depth);
    } else if (type == "Shape") {
      visit_shape(node, m, file);
    }
  }

  struct InlineTarget {
    std::string entry;              ///< the url entry, as written
    std::filesystem::path resolved;  ///< the file it names
  };

  // The file an Inline draws: the first of its url entries that names an
  // existing local file; nullopt for an Inline without url.
  static std::optional<InlineTarget> inline_target(const VrmlNode& node, const std::filesystem::path& path,
                                                           const std::string& file) {
    const VrmlField* url = node.field("url");
    if (url == nullptr || url->strings.empty()) return std::nullopt;
    for (const std::string& entry : url->strings) {
      std::string target = entry.substr(0, entry.find('#'));
      if (target.rfind("file://", 0) == 0) target.erase(0, 7);
      if (target.find("://") != std::string::npos || target.empty()) continue;  // not a local file
      // Lexically normal, so that an Inline inside an archive member stays a member path.
      const std::filesystem::path resolved = (path.parent_path() / target).lexically_normal();
      // An Inline inside an archive stays inside it: its contents do not choose files outside.
      if (const auto location = archive_location(path)) {
        if (!resolved.string().starts_with(location->archive.string() + "/")) continue;
      }
      if (is_input_file(resolved)) return InlineTarget{entry, resolved};
    }
    fail(file, url->line, "Inline: none of its url entries names an existing local file (first: '" +
                              url->strings.front() + "', relative to " + path.parent_path().string() + ")");
  }

  // Marks the file of an Inline as being read (its canonical path, for
  // erasing after); fails if it already is: a file that includes itself.
  std::filesystem::path enter_inline(const VrmlNode& node, const InlineTarget& target, const std::string& file) {
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(target.resolved, error);
    if (inlining_.count(canonical) != 0) {
      fail(file, node.line, "Inline url '" + target.entry + "' includes a file that is already being read (recursion)");
    }
    inlining_.insert(canonical);
    return canonical;
  }

  void visit_inline(const VrmlNode& node, const Matrix& m, const std::filesystem::path& path, const std::string& file,
                    std::size_t depth) {
    const auto target = inline_target(node, path, file);
    if (!target) return;
    const std::filesystem::path canonical = enter_inline(node, *target, file);
    const LoadedFile& inlined = load(target->resolved, target->resolved.string());
    for (const VrmlNodePtr& child : inlined.roots) visit(*child, m, target->resolved, inlined.name, depth + 1);
    inlining_.erase(canonical);
  }

  void count_elements(std::size_t added, const std::string& file, std::size_t line) {
    instanced_ += added;
    if (instanced_ > max_instanced_elements) {
      fail(file, line, "the scene instantiates more than " + std::to_string(max_instanced_elements) +
                           " vertices and triangles (DEF/USE or Inline repeated too often)");
    }
  }

  // Appends points transformed by m; returns the index of the first.
  std::uint32_t add_points(const std::vector<Eigen::Vector3d>& points, const Matrix& m, const std::string& file,
                           std::size_t line) {
    count_elements(points.size(), file, line);
    const auto first = static_cast<std::uint32_t>(mesh_.vertices.size());
    const bool identity = m.matrix().isIdentity(0.0);
    for (const Eigen::Vector3d& p : points) mesh_.vertices.push_back(identity ? p : Eigen::Vector3d(m * p));
    return first;
  }

  void add_triangle(std::array<std::uint32_t, 3> t, bool flip) {
    if (flip) std::swap(t[1], t[2]);
    mesh_.triangles.push_back(t);
    mesh_.triangle_patch.push_back(static_cast<std::uint32_t>(mesh_.patches.size() - 1));
  }

  void visit_shape(const VrmlNode& shape, const Matrix& m, const std::string& file) {
    const VrmlField* geometry = shape.field("geometry");
    if (geometry == nullptr || geometry->nodes.empty()) return;
    const VrmlNode& g = *geometry->nodes.front();
    const std::size_t first_triangle = mesh_.triangles.size();
    mesh_.patches.push_back(MeshPatch{std::string(shape.def_name), {}, {}, 0});
    // A mirroring transform turns counter-clockwise faces clockwise.
    const bool mirrored = m.linear().determinant() < 0.0;
    if (g.type == "IndexedFaceSet") {
      add_face_set(g, m, mirrored, file);
    } else if (g.type == "Box" || g.type == "Cone" || g.type == "Cylinder" || g.type == "Sphere") {
      const PrimitiveMesh piece = primitive(g, file);
      const std::uint32_t first = add_points(piece.points, m, file, g.line);
      count_elements(piece.triangles.size(), file, g.line);
      for (const auto& t : piece.triangles) add_triangle({first + t[0], first + t[1], first + t[2]}, mirrored);
    }
    if (mesh_.triangles.size() == first_triangle) mesh_.patches.pop_back();  // nothing drawn
  }

  static PrimitiveMesh primitive(const VrmlNode& g, const std::string& file) {
    if (g.type == "Box") return box_mesh(vec3(g, "size", Eigen::Vector3d(2, 2, 2), file));
    if (g.type == "Cone") {
      return cone_mesh(scalar(g, "bottomRadius", 1.0, file), scalar(g, "height", 2.0, file), bool_field(g, "side", true),
                       bool_field(g, "bottom", true));
    }
    if (g.type == "Cylinder") {
      return cylinder_mesh(scalar(g, "radius", 1.0, file), scalar(g, "height", 2.0, file), bool_field(g, "side", true),
                           bool_field(g, "top", true), bool_field(g, "bottom", true));
    }
    return sphere_mesh(scalar(g, "radius", 1.0, file));
  }

  // The vertex offset of a Coordinate node under transform m: a Coordinate
  // shared (USE) by several faces sets under the same transform gives
  // shared vertices.
  std::uint32_t coordinate_offset(const VrmlNode& coord, const Matrix& m, const std::string& file) {
    std::array<double, 12> key_matrix;
    Eigen::Map<Eigen::Matrix<double, 3, 4>>(key_matrix.data()) = m.matrix().topRows<3>();
    const auto key = std::make_pair(&coord, key_matrix);
    const auto found = coordinate_offsets_.find(key);
    if (found != coordinate_offsets_.end()) return found->second;
    const VrmlField* point = coord.field("point");
    std::vector<Eigen::Vector3d> points;
    if (point != nullptr) {
      if (point->numbers.size() % 3 != 0) {
        fail(file, point->line, "Coordinate.point: expected x y z triples, found " +
                                    std::to_string(point->numbers.size()) + " numbers");
      }
      points.reserve(point->numbers.size() / 3);
      for (std::size_t i = 0; i + 2 < point->numbers.size(); i += 3) {
        points.emplace_back(point->numbers[i], point->numbers[i + 1], point->numbers[i + 2]);
      }
    }
    const std::uint32_t offset = add_points(points, m, file, coord.line);
    coordinate_offsets_.emplace(key, offset);
    return offset;
  }

  void add_face_set(const VrmlNode& faces, const Matrix& m, bool mirrored, const std::string& file) {
    const VrmlField* coord = faces.field("coord");
    const VrmlField* index = faces.field("coordIndex");
    if (coord == nullptr || coord->nodes.empty() || index == nullptr) return;
    const VrmlNode& coordinate = *coord->nodes.front();
    if (coordinate.type != "Coordinate") {
      fail(file, coord->line, "IndexedFaceSet.coord: expected a Coordinate node, found " + std::string(coordinate.type));
    }
    const std::uint32_t offset = coordinate_offset(coordinate, m, file);
    const VrmlField* point = coordinate.field("point");
    const std::size_t point_count = point == nullptr ? 0 : point->numbers.size() / 3;
    const bool flip = !bool_field(faces, "ccw", true) != mirrored;  // ccw FALSE flips, so does a mirror
    count_elements(index->numbers.size(), file, index->line);

    std::vector<std::uint32_t> polygon;
    std::vector<Eigen::Vector3d> corners;
    std::vector<std::array<std::uint32_t, 3>> pieces;
    const auto close_polygon = [&] {
      if (polygon.size() >= 3) {
        corners.clear();
        for (const std::uint32_t v : polygon) corners.push_back(mesh_.vertices[offset + v]);
        pieces.clear();
        triangulate_polygon(corners, pieces);
        for (const auto& t : pieces) add_triangle({offset + polygon[t[0]], offset + polygon[t[1]], offset + polygon[t[2]]}, flip);
      }
      polygon.clear();
    };
    for (std::size_t i = 0; i < index->numbers.size(); ++i) {
      const double value = index->numbers[i];
      if (value == -1.0) {
        close_polygon();
        continue;
      }
      if (value < 0.0 || value != std::floor(value) || value >= static_cast<double>(point_count)) {
        fail(file, index->line_of_number(i), "IndexedFaceSet.coordIndex[" + std::to_string(i) + "] = " +
                                                 format_shortest(value) + ": expected -1 or an index into the " +
                                                 std::to_string(point_count) + " points of its Coordinate");
      }
      polygon.push_back(static_cast<std::uint32_t>(value));
    }
    close_polygon();  // the last face may omit its -1
  }

  TriMesh mesh_;
  std::map<std::filesystem::path, LoadedFile> files_;
  std::set<std::filesystem::path> inlining_;
  std::map<std::pair<const VrmlNode*, std::array<double, 12>>, std::uint32_t> coordinate_offsets_;
  std::unordered_map<const VrmlNode*, InstancedSize> sizes_;
  std::uint64_t instanced_ = 0;
};

}  // namespace

TriMesh read_vrml(const std::filesystem::path& path) { return SceneBuilder().build(path); }

}  // namespace vakhum
