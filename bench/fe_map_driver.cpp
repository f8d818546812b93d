// One timed BONEMAT mapping for bench/fe_map_bench.py, until `vakhum fe map`
// can read the Abaqus mesh itself: the CT folder is scanned and stacked as
// `vakhum ct` does, the mesh comes as plain text (written by the script).
//
//   fe_map_driver PARAMS CT_DIR MESH.txt OUT.txt
//
// MESH.txt: "nodes N", N lines "id x y z", "elements M", M lines
// "id n1 .. n8" (hexa8) or "id n1 .. n4" (tetra4), node ids.
// OUT.txt: "id hu density E" per element, in mesh order, %.17g. Prints the
// seconds of each stage on stdout as "stage seconds".
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unordered_map>

#include "vakhum/fe/bonemat.h"
#include "vakhum/fe/bonemat_parameters.h"
#include "vakhum/imaging/ct_dataset.h"
#include "vakhum/imaging/dicom_scan.h"
#include "vakhum/imaging/volume_stacking.h"

namespace {

vakhum::FeMesh read_mesh(const char* path) {
  std::ifstream in(path);
  vakhum::FeMesh mesh;
  std::string word;
  std::size_t count = 0;
  in >> word >> count;
  std::unordered_map<std::int64_t, std::uint32_t> index;
  for (std::size_t i = 0; i < count; ++i) {
    std::int64_t id = 0;
    Eigen::Vector3d p;
    in >> id >> p.x() >> p.y() >> p.z();
    index[id] = static_cast<std::uint32_t>(mesh.nodes.size());
    mesh.node_ids.push_back(id);
    mesh.nodes.push_back(p);
  }
  in >> word >> count;
  std::string line;
  std::getline(in, line);
  for (std::size_t i = 0; i < count && std::getline(in, line); ++i) {
    std::istringstream fields(line);
    vakhum::FeElement element;
    fields >> element.id;
    std::int64_t node = 0;
    while (fields >> node) element.nodes.push_back(index.at(node));
    element.type = element.nodes.size() == 4 ? vakhum::ElementType::tetra4 : vakhum::ElementType::hexa8;
    mesh.elements.push_back(element);
  }
  if (!in && !in.eof()) throw std::runtime_error(std::string(path) + ": malformed mesh");
  return mesh;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: fe_map_driver PARAMS CT_DIR MESH.txt OUT.txt\n";
    return 2;
  }
  try {
    auto start = std::chrono::steady_clock::now();
    const vakhum::BonematParameterFile parameters = vakhum::read_bonemat_parameters(argv[1]);
    const auto datasets = vakhum::group_ct_datasets(vakhum::scan_dicom(argv[2]).slices);
    if (datasets.size() != 1) throw std::runtime_error(std::string(argv[2]) + ": expected one CT dataset");
    std::vector<std::string> problems;
    const vakhum::Volume ct = vakhum::load_volume(datasets[0], problems);
    std::printf("load_ct %.4f\n", seconds_since(start));
    start = std::chrono::steady_clock::now();
    const vakhum::FeMesh mesh = read_mesh(argv[3]);
    std::printf("read_mesh %.4f\n", seconds_since(start));
    start = std::chrono::steady_clock::now();
    const vakhum::BonematResult result = vakhum::map_materials(mesh, ct, parameters.options);
    std::printf("map_materials %.4f\n", seconds_since(start));
    std::printf("materials %zu\n", result.mesh.materials.size());
    std::printf("outside_fraction %.6f\n", result.outside_fraction());
    std::FILE* out = std::fopen(argv[4], "w");
    if (!out) throw std::runtime_error(std::string(argv[4]) + ": cannot write");
    for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
      std::fprintf(out, "%lld %.17g %.17g %.17g\n", static_cast<long long>(mesh.elements[e].id), result.hu[e],
                   result.density[e], result.modulus[e]);
    }
    std::fclose(out);
  } catch (const std::exception& error) {
    std::cerr << "fe_map_driver: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
