// ANSYS APDL input reader and writer (guide chapter IV: "ANSYS input
// format"). The reader is ansys_deck.cpp's, shared with the CDB archive;
// the writer follows BONEMAT's and ALBA's exporters
// (albaOpExporterAnsysInputFile.cpp): /PREP7, ET, MP, N, TYPE/MAT/REAL,
// EN with EMORE for nodes 9 on, FINISH.
#include "vakhum/fe/ansys_apdl.h"

#include <algorithm>
#include <map>

#include "ansys_deck.h"
#include "fe_text.h"

namespace vakhum {

FeMesh read_ansys_apdl(const std::filesystem::path& path) { return ansys::read_deck(path, "ansys-apdl"); }

void write_ansys_apdl(const FeMesh& mesh, const std::filesystem::path& path) {
  check_fe_mesh(mesh, path.string());
  const std::string file = path.string();
  auto [elements, itypes] = ansys::ansys_elements(mesh, file);

  std::string out = "/PREP7\n";
  if (!mesh.title.empty()) out += "/TITLE," + mesh.title + '\n';
  for (const auto& [number, itype] : itypes) out += "ET," + std::to_string(itype) + ',' + std::to_string(number) + '\n';
  for (const FeMaterial& m : mesh.materials) {
    const std::string id = std::to_string(m.id);
    out += "MP,EX," + id + ',';
    fe_text::append_real(out, m.youngs_modulus);
    out += "\nMP,NUXY," + id + ',';
    fe_text::append_real(out, m.poisson_ratio);
    out += '\n';
    if (m.density) {
      out += "MP,DENS," + id + ',';
      fe_text::append_real(out, *m.density);
      out += '\n';
    }
  }
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    out += "N," + std::to_string(mesh.node_ids[n]);
    for (int k = 0; k < 3; ++k) {
      out += ',';
      fe_text::append_real(out, mesh.nodes[n][k]);
    }
    out += '\n';
  }
  // An element without material gets a MAT that no MP defines, which the
  // reader drops: the one above every material id.
  std::int64_t no_material = 1;
  for (const FeMaterial& m : mesh.materials) no_material = std::max(no_material, m.id + 1);
  std::int64_t type = 0, material = 0, real = -1;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const FeElement& e = mesh.elements[i];
    const std::int64_t itype = itypes[elements[i].type_number];
    const std::int64_t mat = e.material != 0 ? e.material : no_material;
    if (itype != type || mat != material || e.property != real) {
      type = itype;
      material = mat;
      real = e.property;
      out += "TYPE," + std::to_string(type) + " $ MAT," + std::to_string(material) + " $ REAL," + std::to_string(real) + '\n';
    }
    const std::vector<std::int64_t>& nodes = elements[i].nodes;
    out += "EN," + std::to_string(e.id);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (k > 0 && k % 8 == 0) out += "\nEMORE";  // EN takes 8 nodes, each EMORE 8 more
      out += ',' + (nodes[k] == 0 ? std::string() : std::to_string(nodes[k]));
    }
    out += '\n';
  }
  ansys::write_deck(mesh, "ansys-apdl", out, path);
}

}  // namespace vakhum
