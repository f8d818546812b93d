// Chapter IV: finite-element meshes. Reading and writing every FE format
// (Patran neutral, NASTRAN, ANSYS APDL and CDB, Abaqus, VTU;
// fe/fe_mesh_io.h), the grid-based hexahedral meshing of a bone surface
// (fe/hex_mesh.h), the quality figures (fe/mesh_quality.h), the alignment
// of the lower meshes (fe/align_fe_mesh.h), and BONEMAT's material mapping
// from the CT (§2; fe/bonemat.h, fe/bonemat_parameters.h).
// FeMesh.nodes and node_ids are views of the C++ buffers; the element
// arrays are built for the call (each element holds its own node list).
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "bindings.h"
#include "vakhum/fe/align_fe_mesh.h"
#include "vakhum/fe/bonemat.h"
#include "vakhum/fe/bonemat_parameters.h"
#include "vakhum/fe/fe_info_json.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/fe/hex_mesh.h"
#include "vakhum/fe/mesh_quality.h"
#include "vakhum/io/parse_error.h"
#include "vakhum/surface/tri_mesh.h"

namespace vakhum::python {
namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

ElementType element_type(const std::string& name) {
  const std::optional<ElementType> type = element_type_from_name(name);
  if (!type) throw py::value_error("unknown element type '" + name + "': expected hexa8, tetra4, wedge6, ...");
  return *type;
}

// An FeMesh of one element type from (n, 3) nodes (mm) and (m, k) 0-based
// node indices, ids 1..n and 1..m, no materials; copied.
FeMesh make_fe_mesh(const Points& nodes, const Indices& elements, const std::string& type_name) {
  const ElementType type = element_type(type_name);
  if (nodes.ndim() != 2 || nodes.shape(1) != 3) throw py::value_error("FeMesh: nodes must have shape (n, 3)");
  if (elements.ndim() != 2 || elements.shape(1) != static_cast<py::ssize_t>(node_count(type))) {
    throw py::value_error("FeMesh: elements must have shape (m, " + std::to_string(node_count(type)) + ") for " +
                          type_name);
  }
  const auto p = nodes.unchecked<2>();
  const auto e = elements.unchecked<2>();
  FeMesh mesh;
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    mesh.node_ids.push_back(i + 1);
    mesh.nodes.emplace_back(p(i, 0), p(i, 1), p(i, 2));
  }
  for (py::ssize_t i = 0; i < e.shape(0); ++i) {
    FeElement element{.id = i + 1, .type = type, .nodes = {}, .material = 0, .property = 0};
    for (py::ssize_t k = 0; k < e.shape(1); ++k) {
      if (e(i, k) < 0 || e(i, k) >= p.shape(0)) {
        throw InputError("FeMesh: element " + std::to_string(i) + " refers to node " + std::to_string(e(i, k)) +
                         " of " + std::to_string(p.shape(0)));
      }
      element.nodes.push_back(static_cast<std::uint32_t>(e(i, k)));
    }
    mesh.elements.push_back(std::move(element));
  }
  check_fe_mesh(mesh, "FeMesh");
  return mesh;
}

// (m, k) node indices of elements that all have k nodes.
py::array_t<std::uint32_t> element_array(const FeMesh& mesh) {
  const std::size_t k = mesh.elements.empty() ? 0 : mesh.elements.front().nodes.size();
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.elements.size() * k);
  for (const FeElement& element : mesh.elements) {
    if (element.nodes.size() != k) {
      throw InputError("FeMesh.elements: the elements have different node counts (" + std::to_string(k) + " and " +
                       std::to_string(element.nodes.size()) + "); see element_types");
    }
    indices.insert(indices.end(), element.nodes.begin(), element.nodes.end());
  }
  const auto m = static_cast<py::ssize_t>(mesh.elements.size());
  const auto width = static_cast<py::ssize_t>(k);
  return owning_array<std::uint32_t>(std::move(indices), {m, width}, {width, 1});
}

template <typename Field>
py::array_t<std::int64_t> element_field(const FeMesh& mesh, Field field) {
  std::vector<std::int64_t> values;
  values.reserve(mesh.elements.size());
  for (const FeElement& element : mesh.elements) values.push_back(element.*field);
  const auto m = static_cast<py::ssize_t>(values.size());
  return owning_array<std::int64_t>(std::move(values), {m}, {1});
}

// Each element's E (MPa) or density (g/cm^3), from its material; NaN for
// an element without a material or a material without a density.
py::array_t<double> element_material_values(const FeMesh& mesh, bool density) {
  std::map<std::int64_t, const FeMaterial*> by_id;
  for (const FeMaterial& material : mesh.materials) by_id[material.id] = &material;
  std::vector<double> values;
  values.reserve(mesh.elements.size());
  for (const FeElement& element : mesh.elements) {
    const auto found = by_id.find(element.material);
    const FeMaterial* m = found == by_id.end() ? nullptr : found->second;
    values.push_back(m == nullptr                ? std::numeric_limits<double>::quiet_NaN()
                     : !density                  ? m->youngs_modulus
                     : m->density.has_value()    ? *m->density
                                                 : std::numeric_limits<double>::quiet_NaN());
  }
  const auto n = static_cast<py::ssize_t>(values.size());
  return owning_array<double>(std::move(values), {n}, {1});
}

py::list material_list(const FeMesh& mesh) {
  py::list out;
  for (const FeMaterial& material : mesh.materials) {
    py::dict d;
    d["id"] = material.id;
    d["E"] = material.youngs_modulus;
    d["nu"] = material.poisson_ratio;
    d["density"] = material.density ? py::cast(*material.density) : py::none();
    d["name"] = material.name;
    out.append(d);
  }
  return out;
}

BonematResult bonemat_map(const FeMesh& mesh, const Volume& ct, std::optional<std::filesystem::path> params,
                          std::optional<std::string> method,
                          std::optional<std::size_t> steps, std::optional<double> gap,
                          std::optional<std::string> grouping, std::optional<std::size_t> max_materials,
                          std::optional<double> poisson, std::optional<double> min_modulus, std::size_t threads) {
  py::gil_scoped_release release;
  BonematOptions options = params ? read_bonemat_parameters(*params).options : BonematOptions{};
  if (method) {
    if (*method == "v1") options.method = BonematMethod::v1_hu_average;
    else if (*method == "v2") options.method = BonematMethod::v2_hu_integration;
    else if (*method == "v3") options.method = BonematMethod::v3_modulus_integration;
    else throw InputError("bonemat_map: unknown method '" + *method + "': expected v1, v2 or v3");
  }
  if (grouping) {
    if (*grouping != "mean" && *grouping != "max") {
      throw InputError("bonemat_map: unknown grouping '" + *grouping + "': expected mean or max");
    }
    options.grouping = *grouping == "max" ? GroupDensity::max : GroupDensity::mean;
  }
  if (steps) options.steps = *steps;
  if (gap) options.gap = *gap;
  if (max_materials) options.max_materials = *max_materials;
  if (poisson) options.poisson_ratio = *poisson;
  if (min_modulus) options.min_modulus = *min_modulus;
  options.threads = threads;
  check_bone_density_relations(options.relations, "bonemat_map: the density and elasticity relations");
  return map_materials(mesh, ct, options);
}

py::array_t<double> result_view(py::object self, std::vector<double> BonematResult::*field) {
  auto& values = self.cast<BonematResult&>().*field;
  return view<double>(values.data(), {static_cast<py::ssize_t>(values.size())}, {1}, self);
}

}  // namespace

void bind_fe(py::module_& m) {
  py::class_<FeMesh> fe_mesh(m, "FeMesh",
                             "A finite-element mesh (guide chapter IV): nodes (mm) with their file ids, elements of\n"
                             "any linear or quadratic type in the VTK/Abaqus node order, isotropic materials (E MPa,\n"
                             "density g/cm^3). FeMesh(nodes, elements, type='hexa8'): from arrays of shape (n, 3)\n"
                             "and (m, k), 0-based node indices; ids 1..n and 1..m, no materials; copied.");
  fe_mesh
      .def(py::init(&make_fe_mesh), py::arg("nodes"), py::arg("elements"), py::arg("type") = "hexa8",
           "A mesh of one element type from nodes (n, 3), mm, and elements (m, k), 0-based node indices;\n"
           "both copied. InputError for an index out of range.")
      .def_readwrite("title", &FeMesh::title, "The title: Patran packet 25, NASTRAN TITLE, ANSYS /TITLE, *Heading.")
      .def_property_readonly(
          "nodes",
          [](py::object self) {
            auto& mesh = self.cast<FeMesh&>();
            const auto n = static_cast<py::ssize_t>(mesh.nodes.size());
            return view<double>(mesh.nodes.empty() ? nullptr : mesh.nodes.front().data(), {n, 3}, {3, 1}, self);
          },
          "The node positions, shape (n, 3) float64, mm: a view of the mesh's memory (.base is the mesh, no\n"
          "copy); writing to it moves the nodes, and write_fe_mesh writes the change.")
      .def_property_readonly(
          "node_ids",
          [](py::object self) {
            auto& mesh = self.cast<FeMesh&>();
            return view<std::int64_t>(mesh.node_ids.data(), {static_cast<py::ssize_t>(mesh.node_ids.size())}, {1},
                                      self);
          },
          "The file's node ids, shape (n,) int64: a view of the mesh's memory.")
      .def_property_readonly("elements", &element_array,
                             "The element corners, shape (m, k) uint32: 0-based indices into nodes (hexa8: k = 8,\n"
                             "bottom face 0-1-2-3, node 4 above node 0), 0xffffffff for a missing mid-side node.\n"
                             "Built for the call (each element keeps its own node list in C++): a copy. InputError\n"
                             "when the elements have different node counts.")
      .def_property_readonly(
          "element_types",
          [](const FeMesh& mesh) {
            std::vector<std::string_view> names;
            names.reserve(mesh.elements.size());
            for (const FeElement& e : mesh.elements) names.push_back(element_type_name(e.type));
            return names;
          },
          "The type of each element: 'hexa8', 'tetra4', 'wedge6', 'tetra10', ...")
      .def_property_readonly(
          "element_ids", [](const FeMesh& mesh) { return element_field(mesh, &FeElement::id); },
          "The file's element ids, shape (m,) int64 (a copy).")
      .def_property_readonly(
          "element_materials", [](const FeMesh& mesh) { return element_field(mesh, &FeElement::material); },
          "The material id of each element, shape (m,) int64 (0: none; a copy); see materials.")
      .def_property_readonly(
          "element_E", [](const FeMesh& mesh) { return element_material_values(mesh, false); },
          "Each element's Young's modulus from its material, shape (m,), MPa; NaN without a material (a copy).")
      .def_property_readonly(
          "element_density", [](const FeMesh& mesh) { return element_material_values(mesh, true); },
          "Each element's density from its material, shape (m,), g/cm^3; NaN where none is given (a copy).")
      .def_property_readonly("materials", &material_list,
                             "The materials: a list of dicts {id, E (MPa), nu, density (g/cm^3 or None), name}.")
      .def("__repr__", [](const FeMesh& mesh) {
        return "<vakhum.FeMesh: " + std::to_string(mesh.nodes.size()) + " nodes, " +
               std::to_string(mesh.elements.size()) + " elements, " + std::to_string(mesh.materials.size()) +
               " materials>";
      });

  m.def("read_fe_mesh", &read_fe_mesh, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads an FE mesh (guide chapter IV): Patran 2.5 neutral, NASTRAN bulk data, ANSYS APDL or CDB,\n"
        "Abaqus .inp, VTU, the format from the content (a HyperMesh ANSYS deck named .inp is ANSYS); also a\n"
        "member of a zip archive (DATA/vakhum_fem/subj006_fem.zip/femur_r_level3.neu). Node ids, element ids,\n"
        "types and materials as the file has them; mm.");
  m.def(
      "write_fe_mesh",
      [](const FeMesh& mesh, const std::filesystem::path& path, std::optional<std::string> format) {
        std::optional<FeFormat> chosen;
        if (format) {
          chosen = fe_format_from_name(*format);
          if (!chosen) {
            throw py::value_error("unknown FE format '" + *format +
                                  "': expected patran, nastran, ansys-apdl, ansys-cdb, abaqus or vtu");
          }
        }
        py::gil_scoped_release release;
        write_fe_mesh(mesh, path, chosen);
      },
      py::arg("mesh"), py::arg("path"), py::arg("format") = py::none(),
      "Writes an FE mesh (guide chapter IV) in the format of the extension (.neu .bdf .nas .dat .ans .mac\n"
      ".cdb .inp .vtu) or of format='patran' | 'nastran' | 'ansys-apdl' | 'ansys-cdb' | 'abaqus' | 'vtu';\n"
      "atomically. InputError for a mesh the format cannot hold.");
  m.def(
      "fe_mesh",
      [](const TriMesh& surface, int level, double element_size, double min_scaled_jacobian, int passes,
         std::size_t threads) {
        HexMeshOptions options;
        options.level = level;
        options.element_size = element_size;
        options.min_scaled_jacobian = min_scaled_jacobian;
        options.passes = passes;
        options.threads = threads;
        py::gil_scoped_release release;
        return hex_mesh(surface, options);
      },
      py::arg("surface"), py::arg("level") = 3, py::kw_only(), py::arg("element_size") = 0.0,
      py::arg("min_scaled_jacobian") = 0.3, py::arg("passes") = 24, py::arg("threads") = 0,
      "A linear hexahedral (hexa8) mesh of the solid a closed surface bounds, grid-based as HEXAR made the\n"
      "VAKHUM meshes (guide chapter IV), as `vakhum fe mesh`: level 1 (coarsest) to 6 gives the element\n"
      "size h = V^(1/3) / 10 / 2^((level - 1) / 2) mm, element_size > 0 gives h in mm instead; every element\n"
      "keeps a scaled Jacobian of at least min_scaled_jacobian. InputError for a surface that is not closed\n"
      "and consistently oriented.");
  m.def(
      "fe_info",
      [](const FeMesh& mesh, const TriMesh* surface) {
        FeQuality quality;
        {
          py::gil_scoped_release release;
          quality = fe_quality(mesh, surface);
        }
        return to_python(fe_info_json(mesh, quality));
      },
      py::arg("mesh"), py::arg("surface") = py::none(),
      "The measures of an FE mesh (guide chapter IV), as `vakhum fe info --json`: a dict with nodes,\n"
      "elements, element_types {name: count}, materials, bounding_box {min, max} (mm), volume (mm^3), and\n"
      "quality: Verdict's scaled Jacobian of the hexa8 (scaled_jacobian_min, _p1, _mean; 1 is a cuboid),\n"
      "inverted_elements, boundary_faces; with a surface also surface_volume, volume_ratio and the\n"
      "distance from the outer faces to it (hausdorff, rms, mean_distance, mm; distance_samples).");
  m.def(
      "align_fe_mesh",
      [](const FeMesh& mesh, const Points& matrix) {
        if (matrix.ndim() != 2 || matrix.shape(0) != 4 || matrix.shape(1) != 4) {
          throw py::value_error("align_fe_mesh: expected a 4 x 4 matrix");
        }
        Eigen::Matrix4d c;
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) c(i, j) = matrix.at(i, j);
        py::gil_scoped_release release;
        return align_fe_mesh(mesh, c, "align_fe_mesh");
      },
      py::arg("mesh"), py::arg("matrix"),
      "The mesh with every node x moved to C x (guide chapter IV: the lower meshes registered with\n"
      "C_low->up, §5), C a 4 x 4 homogeneous matrix in mm; elements, ids and materials unchanged. InputError\n"
      "for a matrix whose linear part has a determinant <= 0.");

  py::class_<BonematResult> result(m, "BonematResult",
                                   "What bonemat_map made (guide chapter IV §2): the mapped mesh, each element's HU,\n"
                                   "density and E, and the materials they were grouped into.");
  result
      .def_property_readonly(
          "mesh", [](BonematResult& r) -> FeMesh& { return r.mesh; }, py::return_value_policy::reference_internal,
          "The input mesh, elements in their order, each with the material of its group; materials by E,\n"
          "id 1 the stiffest. The result's own mesh (no copy), kept alive with the result.")
      .def_property_readonly(
          "hu", [](py::object self) { return result_view(self, &BonematResult::hu); },
          "Shape (m,): each element's HU (v1 the mean, v2 and v3 the integral); a view (.base is the result).")
      .def_property_readonly(
          "density", [](py::object self) { return result_view(self, &BonematResult::density); },
          "Shape (m,): each element's density rho(HU), g/cm^3; a view.")
      .def_property_readonly(
          "modulus", [](py::object self) { return result_view(self, &BonematResult::modulus); },
          "Shape (m,): each element's Young's modulus before grouping, MPa (v3: E integrated); a view.")
      .def_property_readonly(
          "materials",
          [](const BonematResult& r) { return to_python(material_groups_json(r.binning.groups)); },
          "The groups, stiffest first, as `vakhum fe map --json` lists them: dicts {E (MPa), density, elements}.")
      .def_property_readonly(
          "gap", [](const BonematResult& r) { return r.binning.gap; },
          "The binning gap used, MPa (widened when max_materials asked for fewer materials).")
      .def_readonly("samples", &BonematResult::samples, "CT samples taken.")
      .def_readonly("samples_outside", &BonematResult::samples_outside, "Samples outside the CT (they read air).")
      .def_readonly("elements_outside", &BonematResult::elements_outside,
                    "Elements with at least one sample outside the CT.")
      .def("write_frequency",
           [](const BonematResult& r, const std::filesystem::path& path) {
             write_material_frequency(r.binning.groups, path);
           },
           py::arg("path"), "Guide chapter IV (BONEMAT materials): "
                            "Writes BONEMAT's frequency file: rho, E and element count per material.");

  m.def("bonemat_map", &bonemat_map, py::arg("mesh"), py::arg("ct"), py::kw_only(), py::arg("params") = py::none(), py::arg("method") = py::none(), py::arg("steps") = py::none(),
        py::arg("gap") = py::none(), py::arg("grouping") = py::none(), py::arg("max_materials") = py::none(),
        py::arg("poisson") = py::none(), py::arg("min_modulus") = py::none(), py::arg("threads") = 0,
        "BONEMAT (guide chapter IV §2), as `vakhum fe map`: the material of every hexa8 or tetra4 element\n"
        "from the CT, a Volume (vakhum.read_ct(folder, dataset)), the nodes in its frame (mm).\n"
        "method 'v1' (HU averaged), 'v2' (HU integrated,\n"
        "the default) or 'v3' (E integrated), steps sub-cells per axis, rho = a + b HU and E = a + b rho^c\n"
        "(Pegg & Gill 2016 by default, or params: py_bonemat_abaqus's parameter file or our .json, which\n"
        "the other keywords override), moduli grouped with `gap` MPa (at most max_materials), grouping\n"
        "'mean' | 'max' for a material's density. Returns a BonematResult.");
}

}  // namespace vakhum::python
