// fuzz_seeds OUT: writes small, valid seed inputs for every harness into
// OUT/<harness>/, with the library's own writers (and GDCM and libzip for
// DICOM and zip), so that the fuzzers start from files that the readers
// accept in each encoding: STL binary and ASCII, SURF ASCII and BINARY,
// VRML plain and gzip, OBJ, PLY ASCII and binary, a short PGD trial, the
// text tables, NRRD raw and gzip, NIfTI plain and gzip, DICOM in each
// transfer syntax GDCM encodes here, zip archives stored and deflated.
// scripts/fuzz.sh adds the test fixtures and ../shared/reference to them.
#include <zip.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "../imaging/synthetic_ct.h"
#include "vakhum/fe/fe_mesh_io.h"
#include "vakhum/imaging/fiducial_table.h"
#include "vakhum/imaging/nifti.h"
#include "vakhum/imaging/nrrd.h"
#include "vakhum/io/gzip.h"
#include "vakhum/io/input_file.h"
#include "vakhum/kinematics/example_trial.h"
#include "vakhum/kinematics/pgd.h"
#include "vakhum/landmarks/landmark_table_io.h"
#include "vakhum/skeleton/alignment.h"
#include "vakhum/skeleton/registration_table.h"
#include "vakhum/surface/obj.h"
#include "vakhum/surface/ply.h"
#include "vakhum/surface/stl.h"
#include "vakhum/surface/surf.h"
#include "vakhum/surface/vrml.h"

namespace {

namespace fs = std::filesystem;
using namespace vakhum;

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// Two patches of a tetrahedron, so that patch labels are exercised.
TriMesh tetrahedron() {
  TriMesh mesh;
  mesh.vertices = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
  mesh.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  mesh.triangle_patch = {0, 0, 1, 1};
  mesh.patches = {MeshPatch{"bone", "Exterior", "Bone", 1}, MeshPatch{"cap", "Exterior", "Bone", 2}};
  return mesh;
}

void surfaces(const fs::path& out) {
  const TriMesh mesh = tetrahedron();
  write_stl(mesh, out / "stl" / "tetra_binary.stl", StlEncoding::binary);
  write_stl(mesh, out / "stl" / "tetra_ascii.stl", StlEncoding::ascii);
  write_surf(mesh, out / "surf" / "tetra_ascii.surf", SurfEncoding::ascii);
  write_surf(mesh, out / "surf" / "tetra_binary.surf", SurfEncoding::binary);
  write_vrml(mesh, out / "vrml" / "tetra.wrl");
  write_bytes(out / "vrml" / "tetra.wrl.gz", gzip_compress(read_file(out / "vrml" / "tetra.wrl")));
  write_obj(mesh, out / "obj" / "tetra.obj");
  write_ply(mesh, out / "ply" / "tetra_ascii.ply", PlyEncoding::ascii);
  write_ply(mesh, out / "ply" / "tetra_binary.ply", PlyEncoding::binary_little_endian);
}

// The example trial with 3 frames a DOF block: every record kind, short.
void kinematics(const fs::path& out) {
  Trial trial = example_trial();
  for (PgdRecord& record : trial.records) {
    if (auto* dof = std::get_if<DofRecord>(&record)) dof->rows.resize(std::min<std::size_t>(dof->rows.size(), 18));
  }
  write_pgd(trial, out / "pgd" / "example_3_frames.pgd");
}

void tables(const fs::path& out) {
  LandmarkTable landmarks;
  landmarks.has_status = true;
  landmarks.rows = {{1, "IS2", 1, 1, {-88.5, -67.6, 257.4}},
                    {2, "IPY", 1, 1, {31.5, 91.2, 198.1}},
                    {3, "RIT", 1, 0, {95.6, -46.4, 290.5}},
                    {4, "RAC", 2, 2, {0.000001, -1e-6, 12345.678901}}};
  write_landmark_table(landmarks, out / "landmark_table" / "manual.tsv");
  landmarks.has_status = false;
  write_landmark_table(landmarks, out / "landmark_table" / "virtual.tsv");

  RegistrationTable registration;
  registration.entries = {{"subject006", "pelvis", {69.2822, -69.2822, 69.2822}, {184.717, -1483, -220.116}},
                          {"subject006", "right_shank", {-137.9453, 139.2437, -135.8641}, {195.047, -1994.72, -257.861}},
                          {"subject001", "left_foot", {67.7399, -68.0803, 69.2986}, {184.025, -426.889, -293.725}}};
  write_registration_table_tsv(registration, out / "registration_table" / "table3_part.tsv");

  Alignment alignment;
  alignment.matrix << 0.99985, -0.01745, 0, 1.5,  //
      0.01745, 0.99985, 0, -1002.25,              //
      0, 0, 1, 0.125,                             //
      0, 0, 0, 1;
  write_alignment(alignment, out / "alignment" / "c_low_up.txt");
  alignment.matrix = Eigen::Matrix4d::Identity();
  alignment.from_frame = "up";
  alignment.to_frame = "low";
  write_alignment(alignment, out / "alignment" / "identity_up_low.txt");

  write_fiducial_table({{1, {-12.503112, 84.2, -301.77}, 2.512, 2531, 43}, {2, {0.1, -5, 1e-6}, 3, 2498, 7}},
                       out / "fiducial_table" / "up.tsv", "fiducial balls of up/");
}

Volume small_volume() {
  Volume volume;
  volume.columns = 3;
  volume.rows = 2;
  volume.slices = 2;
  volume.origin = {-10.5, 20.25, 3};
  volume.column_spacing = 0.8;
  volume.row_spacing = 0.9;
  volume.slice_offsets = {0, 1.5};
  volume.voxels.resize(12);
  for (std::size_t i = 0; i < volume.voxels.size(); ++i) volume.voxels[i] = static_cast<std::int16_t>(-1024 + 300 * static_cast<int>(i));
  return volume;
}

void volumes(const fs::path& out) {
  const Volume volume = small_volume();
  const fs::path nrrd = out / "nrrd" / "small_raw.nrrd";
  write_nrrd(volume, nrrd);
  // The same with gzip encoding: the header's encoding line swapped, the data compressed.
  const std::string raw = read_file(nrrd);
  const std::size_t data = raw.find("\n\n");
  std::string header = raw.substr(0, data + 2);
  const std::size_t encoding = header.find("encoding: raw");
  if (data != std::string::npos && encoding != std::string::npos) {
    header.replace(encoding, 13, "encoding: gzip");
    write_bytes(out / "nrrd" / "small_gzip.nrrd", header + gzip_compress(std::string_view(raw).substr(data + 2)));
  }
  write_nifti(volume, out / "nifti" / "small.nii");
  write_nifti(volume, out / "nifti" / "small.nii.gz");
}

void dicom(const fs::path& out) {
  test::SyntheticStudy study = test::new_study();
  study.size = 8;
  const std::vector<std::pair<gdcm::TransferSyntax::TSType, std::string>> syntaxes = {
      {gdcm::TransferSyntax::ExplicitVRLittleEndian, "explicit_le"},
      {gdcm::TransferSyntax::ImplicitVRLittleEndian, "implicit_le"},
      {gdcm::TransferSyntax::ExplicitVRBigEndian, "explicit_be"},
      {gdcm::TransferSyntax::RLELossless, "rle"},
      {gdcm::TransferSyntax::JPEGLosslessProcess14_1, "jpeg_lossless"},
      {gdcm::TransferSyntax::JPEGLSLossless, "jpeg_ls"},
      {gdcm::TransferSyntax::JPEG2000Lossless, "jpeg2000"},
  };
  for (const auto& [syntax, name] : syntaxes) {
    test::SyntheticSeries series;
    series.z = {12.5};
    series.syntax = syntax;
    try {
      test::write_synthetic_slice(out / "dicom" / (name + ".dcm"), study, series, "1.2.3.4." + std::to_string(syntax), 12.5,
                                  1);
    } catch (const std::exception& error) {
      std::cerr << "fuzz_seeds: no " << name << " DICOM seed: " << error.what() << '\n';
    }
  }
}

struct Member {
  std::string name;
  std::string bytes;
  bool store = false;
  bool folder = false;
};

void write_zip(const fs::path& file, const std::vector<Member>& members) {
  int code = 0;
  zip_t* zip = zip_open(file.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (zip == nullptr) throw std::runtime_error("libzip cannot create " + file.string());
  for (const Member& member : members) {
    zip_int64_t index;
    if (member.folder) {
      index = zip_dir_add(zip, member.name.c_str(), ZIP_FL_ENC_UTF_8);
    } else {
      zip_source_t* source = zip_source_buffer(zip, member.bytes.data(), member.bytes.size(), 0);
      index = source == nullptr ? -1 : zip_file_add(zip, member.name.c_str(), source, ZIP_FL_ENC_UTF_8);
      if (index >= 0) {
        zip_set_file_compression(zip, static_cast<zip_uint64_t>(index), member.store ? ZIP_CM_STORE : ZIP_CM_DEFLATE,
                                 0);
      }
    }
    if (index < 0) {
      zip_discard(zip);
      throw std::runtime_error("libzip cannot add " + member.name);
    }
  }
  if (zip_close(zip) != 0) {
    zip_discard(zip);
    throw std::runtime_error("libzip cannot write " + file.string());
  }
}

void archives(const fs::path& out) {
  const std::string stl = read_file(out / "stl" / "tetra_ascii.stl");
  const std::string text(600, 'v');  // compresses well: a deflated member
  write_zip(out / "zip" / "stored_and_deflated.zip",
            {{"femur_r.stl", stl, true}, {"DOC/", "", false, true}, {"DOC/notes.txt", text, false}});
  write_zip(out / "zip" / "nested.zip", {{"subj006/seq1/IM1", std::string(64, '\0'), true},
                                        {"subj006/inner.zip", read_file(out / "zip" / "stored_and_deflated.zip"), true}});
}

// A hexahedron and a tetrahedron with a material, in every FE format.
void fe_models(const fs::path& out) {
  FeMesh mesh;
  mesh.title = "fuzz seed";
  mesh.node_ids = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  mesh.nodes = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}, {5, 5, 20}};
  mesh.elements.push_back({1, ElementType::hexa8, {0, 1, 2, 3, 4, 5, 6, 7}, 1, 1});
  mesh.elements.push_back({2, ElementType::tetra4, {4, 5, 6, 8}, 1, 1});
  mesh.materials.push_back({1, 17000, 0.3, 1.8, ""});
  for (const char* name : {"seed.neu", "seed.bdf", "seed.ans", "seed.cdb", "seed.inp", "seed.vtu"}) {
    write_fe_mesh(mesh, out / "fe" / name);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1];
  try {
    for (const char* harness : {"stl", "surf", "vrml", "obj", "ply", "pgd", "landmark_table", "registration_table",
                                "alignment", "nrrd", "nifti", "dicom", "zip", "fe", "fiducial_table"}) {
      fs::create_directories(out / harness);
    }
    surfaces(out);
    kinematics(out);
    tables(out);
    volumes(out);
    dicom(out);
    archives(out);
    fe_models(out);
  } catch (const std::exception& error) {
    std::cerr << "fuzz_seeds: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
