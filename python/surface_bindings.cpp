// Chapter III: bone surface models as (V, F) arrays. Reading and writing
// every format (STL, SURF, VRML, OBJ, PLY; surface/mesh_io.h), the measures
// and defects (surface/mesh_checks.h), decimation to a facet count or to
// the Table 2 resolutions (§3.3; surface/decimate.h, decimate_shells.h) and
// the Metro distance between two surfaces (surface/mesh_distance.h).
// Mesh.vertices and Mesh.faces are views of the TriMesh buffers.
#include <optional>
#include <string>

#include "bindings.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/decimate.h"
#include "vakhum/surface/decimate_shells.h"
#include "vakhum/surface/mesh_checks.h"
#include "vakhum/surface/mesh_distance.h"
#include "vakhum/surface/mesh_io.h"
#include "vakhum/surface/mesh_json.h"
#include "vakhum/surface/model_resolution.h"

namespace vakhum::python {
namespace {

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
static_assert(sizeof(std::array<std::uint32_t, 3>) == 3 * sizeof(std::uint32_t));

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Faces = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// A TriMesh from (V, 3) positions and (F, 3) corner indices, copied (the
// arrays are the caller's); InputError (check_tri_mesh) for an index out of
// range or a coordinate that is not finite.
TriMesh make_mesh(const Points& vertices, const Faces& faces) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3) throw py::value_error("Mesh: vertices must have shape (n, 3)");
  if (faces.ndim() != 2 || faces.shape(1) != 3) throw py::value_error("Mesh: faces must have shape (m, 3)");
  const auto v = vertices.unchecked<2>();
  const auto f = faces.unchecked<2>();
  TriMesh mesh;
  mesh.vertices.resize(static_cast<std::size_t>(vertices.shape(0)));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) mesh.vertices[i][k] = v(static_cast<py::ssize_t>(i), k);
  }
  mesh.triangles.resize(static_cast<std::size_t>(faces.shape(0)));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t index = f(static_cast<py::ssize_t>(i), k);
      if (index < 0 || index >= static_cast<std::int64_t>(mesh.vertices.size())) {
        throw InputError("Mesh: face " + std::to_string(i) + " refers to vertex " + std::to_string(index) + " of " +
                         std::to_string(mesh.vertices.size()));
      }
      mesh.triangles[i][k] = static_cast<std::uint32_t>(index);
    }
  }
  check_tri_mesh(mesh, "Mesh");
  return mesh;
}

// decimate() to `facets`, or decimate_shells() to the Table 2 count of
// `resolution` (each shell its own: the bone its patch names, else its share
// of `bone`'s count), as `vakhum mesh decimate` does.
TriMesh decimate_mesh(const TriMesh& mesh, std::optional<std::size_t> facets, std::optional<std::string> resolution,
                      std::optional<std::string> bone, double max_normal_turn_degrees, double boundary_weight,
                      double min_facet_quality) {
  if (facets.has_value() == resolution.has_value()) {
    throw py::value_error("decimate: give either facets=N or resolution='medium' | 'small'");
  }
  if (bone && !resolution) throw py::value_error("decimate: bone= is for resolution=");
  DecimateOptions options;
  options.max_normal_turn_degrees = max_normal_turn_degrees;
  options.boundary_weight = boundary_weight;
  options.min_facet_quality = min_facet_quality;
  py::gil_scoped_release release;
  if (facets) {
    options.target_facets = *facets;
    return decimate(mesh, options).mesh;
  }
  const ModelResolution level = parse_model_resolution(*resolution);
  std::optional<std::size_t> file_target;
  if (bone) file_target = model_resolution_facets(*bone, level);
  return decimate_shells(mesh, shell_targets(mesh, file_target, level), options).result.mesh;
}

}  // namespace

void bind_surface(py::module_& m) {
  py::class_<TriMesh> mesh(m, "Mesh",
                           "A bone surface model (guide chapter III): an indexed triangle mesh, mm.\n"
                           "Mesh(vertices, faces): from arrays of shape (n, 3) (mm) and (m, 3) (0-based vertex\n"
                           "indices, corners counter-clockwise seen from outside), copied into the mesh.");
  mesh.def(py::init(&make_mesh), py::arg("vertices"), py::arg("faces"),
           "A mesh from vertices (n, 3), mm, and faces (m, 3), 0-based indices; both copied. InputError for an\n"
           "index out of range or a coordinate that is not finite.")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            auto& t = self.cast<TriMesh&>();
            const auto n = static_cast<py::ssize_t>(t.vertices.size());
            return view<double>(t.vertices.empty() ? nullptr : t.vertices.front().data(), {n, 3}, {3, 1}, self);
          },
          "The vertex positions, shape (n, 3) float64, mm: a view of the mesh's memory (.base is the mesh, no\n"
          "copy); writing to it moves the vertices, and write_mesh writes the change.")
      .def_property_readonly(
          "faces",
          [](py::object self) {
            auto& t = self.cast<TriMesh&>();
            const auto n = static_cast<py::ssize_t>(t.triangles.size());
            return view<std::uint32_t>(t.triangles.empty() ? nullptr : t.triangles.front().data(), {n, 3}, {3, 1},
                                       self);
          },
          "The triangles, shape (m, 3) uint32: 0-based indices into vertices, counter-clockwise seen from\n"
          "outside. A view of the mesh's memory (.base is the mesh, no copy).")
      .def_property_readonly(
          "face_patch",
          [](py::object self) {
            auto& t = self.cast<TriMesh&>();
            const auto n = static_cast<py::ssize_t>(t.triangle_patch.size());
            return view<std::uint32_t>(t.triangle_patch.data(), {n}, {1}, self);
          },
          "Shape (m,) uint32: the index into patch_names of each face, or shape (0,) when the file has no\n"
          "patches (SURF patches, STL solids, OBJ groups). A view of the mesh's memory.")
      .def_property_readonly(
          "patch_names",
          [](const TriMesh& t) {
            std::vector<std::string> names;
            for (const MeshPatch& p : t.patches) names.push_back(p.name);
            return names;
          },
          "The names of the patches face_patch refers to: an STL solid, an OBJ group, an Amira SURF patch.")
      .def("__repr__", [](const TriMesh& t) {
        return "<vakhum.Mesh: " + std::to_string(t.vertices.size()) + " vertices, " +
               std::to_string(t.triangles.size()) + " faces>";
      });

  m.def("read_mesh", &read_mesh, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads a bone surface model (guide chapter III): STL (binary or ASCII), Amira SURF, VRML (.wrl,\n"
        ".wrl.gz), OBJ or PLY, the format from the content, else the extension; also a member of a zip\n"
        "archive (DATA/vakhum_stl/subj006_femur_r_full.zip/femur_r.stl). Coordinates in mm.");
  m.def(
      "write_mesh",
      [](const TriMesh& t, const std::filesystem::path& path, bool ascii) {
        py::gil_scoped_release release;
        write_mesh(t, path, MeshWriteOptions{ascii});
      },
      py::arg("mesh"), py::arg("path"), py::arg("ascii") = false,
      "Writes a surface model (guide chapter III) in the format of the extension: .stl .surf .wrl .vrml\n"
      ".wrl.gz .obj .ply; ascii=True for ASCII STL, SURF or PLY (binary by default). Written whole or not at\n"
      "all; InputError for a bad mesh, OutputPathError for an unknown extension or a missing folder.");
  m.def(
      "mesh_info",
      [](const TriMesh& t, double degenerate_ratio, std::size_t max_self_intersections) {
        const MeshCheckOptions options{degenerate_ratio, max_self_intersections};
        MeshReport report;
        {
          py::gil_scoped_release release;
          report = check_mesh(t, options);
        }
        return to_python(mesh_report_json(report, options));
      },
      py::arg("mesh"), py::arg("degenerate_ratio") = 1e-6, py::arg("max_self_intersections") = 1000,
      "The measures and defects of a surface model (guide chapter III), as `vakhum mesh info --json`:\n"
      "a dict with vertices, facets, bounding_box {min, max} (mm), area_mm2, volume_mm3 and\n"
      "signed_volume_mm3 (divergence theorem; positive for outward normals), components, boundary_edges,\n"
      "non_manifold_edges/vertices, degenerate/duplicate facets, misoriented_edges, self_intersections\n"
      "(at least, when self_intersections_capped; 0 for no limit), closed, manifold, watertight, ...");
  m.def("decimate", &decimate_mesh, py::arg("mesh"), py::kw_only(), py::arg("facets") = py::none(),
        py::arg("resolution") = py::none(), py::arg("bone") = py::none(), py::arg("max_normal_turn_degrees") = 60.0,
        py::arg("boundary_weight") = 1000.0, py::arg("min_facet_quality") = 0.001,
        "A decimated copy of a surface model (guide §3.3), by quadric error edge collapse (Garland &\n"
        "Heckbert 1997), as `vakhum mesh decimate`: facets=N for N facets in all, or resolution='medium' |\n"
        "'small' for the Table 2 counts, each shell to its own (a shell whose patch names a bone gets that\n"
        "bone's count, the others their share of bone=...'s count). A closed manifold stays closed; where\n"
        "the topology forbids the target the result stops above it (compare len(result.faces)).");
  m.def(
      "model_resolution_facets",
      [](std::string_view bone, std::string_view resolution) {
        return model_resolution_facets(bone, parse_model_resolution(resolution));
      },
      py::arg("bone"), py::arg("resolution"),
      "The facet count that Table 2 (guide §3.3) gives a bone ('femur', 'iliac', 'fabella', ...) at the\n"
      "'medium' or 'small' resolution; InputError for an unknown bone or an NA entry.");
  m.def(
      "mesh_distance",
      [](const TriMesh& a, const TriMesh& b, std::size_t samples, double spacing, std::size_t threads) {
        DistanceOptions options;
        options.samples = samples;
        options.spacing = spacing;
        options.threads = threads;
        SurfaceDistance d;
        {
          py::gil_scoped_release release;
          d = surface_distance(a, b, options);
        }
        return to_python(surface_distance_json(d));
      },
      py::arg("a"), py::arg("b"), py::arg("samples") = 800000, py::arg("spacing") = 0.0, py::arg("threads") = 0,
      "The distance between two surfaces (guide chapter III), as Metro measures it (Cignoni et al. 1998)\n"
      "and `vakhum mesh distance --json` prints it: about `samples` points over each surface (or one per\n"
      "spacing^2 mm^2), exact point-to-surface distances. A dict: a_to_b and b_to_a {max_mm, mean_mm,\n"
      "rms_mm (area-weighted), max_at, samples, area_mm2}, and the symmetric hausdorff_mm, mean_mm, rms_mm.\n"
      "threads 0: $VAKHUM_THREADS, else one per core.");
}

}  // namespace vakhum::python
