cmake_minimum_required(VERSION 3.25)
project(vakhum VERSION 0.1.0 LANGUAGES CXX)

# vakhum: a toolkit for the VAKHUM lower-limb database (see README.md).
option(VAKHUM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VAKHUM_BUILD_BENCH "Build the Google Benchmark kernels in bench/" OFF)
# The libFuzzer harnesses of tests/fuzz/ (scripts/fuzz.sh). Needs clang: the
# whole build (library, CLI, tests) is then instrumented with ASan + UBSan,
# so that the same build folder also runs the CTest suite under sanitizers.
option(VAKHUM_FUZZ "Build the libFuzzer harnesses, everything under ASan and UBSan (clang)" OFF)
# The Python module `vakhum` (python/, docs/python.md) is built when pybind11
# (Debian pybind11-dev) and the Python headers (python3-dev) are found; see
# VAKHUM_PYTHON below.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(VAKHUM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VAKHUM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Every target: sanitizers, with UB fatal, and libFuzzer's coverage
  # instrumentation without its main(); the harnesses link -fsanitize=fuzzer.
  # (scripts/fuzz.sh chooses the optimisation and debug flags: -O1 -gline-tables-only.)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fsanitize=fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(GDCM REQUIRED)  # DICOM CT datasets (guide chapter II)
find_package(PNG REQUIRED)   # CT slice images
# The DATA section's .zip archives, read in place (guide chapter I). Through
# pkg-config: Debian's libzip CMake config also demands the zipcmp/zipmerge/
# ziptool programs, which are separate packages.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip>=1.7)
find_package(SQLite3 3.35 REQUIRED)  # the repository catalog (FTS5 search, UPSERT ... RETURNING)
# The catalog's second backend, PostgreSQL, shared by several `vakhum serve`
# processes (docs/deployment.md). Through pkg-config: Debian's libpqxx 6.4
# ships no CMake config.
pkg_check_modules(LIBPQXX REQUIRED IMPORTED_TARGET libpqxx>=6.4)
find_package(OpenSSL REQUIRED)       # SHA-256 of every catalog entry (EVP)
find_package(TIFF REQUIRED)          # the TIFF image of each FE mesh (guide chapter IV)
find_package(Freetype REQUIRED)      # the titles and colour-bar labels of rendered pictures
# The website's HTTP server (vakhum serve): Boost.Beast over Boost.Asio,
# header-only (Debian libboost-dev).
find_package(Boost 1.74 REQUIRED)
include(GNUInstallDirs)
# The Python module: pybind11 over the system's Python 3, the one whose
# Debian packages (numpy, scipy, meshio, pydicom, pytest) the module's tests
# and users import; another interpreter is chosen with -DPython_EXECUTABLE=.
# Not under the fuzz build (a sanitized module cannot load in a plain python3).
if(NOT VAKHUM_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
include(CMakeDependentOption)
cmake_dependent_option(VAKHUM_PYTHON "Build the Python module vakhum (pybind11)" ON
                       "Python_FOUND;pybind11_FOUND;NOT VAKHUM_FUZZ" OFF)
# The font of those texts (Debian fonts-dejavu-core); VAKHUM_FONT overrides it at run time.
find_file(VAKHUM_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED)

# Build time (docs/building.md). The library is built as a unity build: its
# sources are compiled 16 at a time as one translation unit, so that the
# headers are parsed, and the templates they share instantiated, once per
# batch (2.3 times faster at -O3); hence no two sources may give one name to
# different things, even inside an anonymous namespace.
# -DVAKHUM_UNITY_BUILD=OFF compiles source by source.
option(VAKHUM_UNITY_BUILD "Compile the sources in batches (16 for the library, 8 for the CLI and the tests)" ON)
# The CLI and the tests are unity builds too, 8 sources a batch, under the
# same rule. They, and the Python module, also use precompiled headers: the
# standard, Eigen and JSON headers that most of their sources include are
# parsed once per target. -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without.
set(VAKHUM_PRECOMPILED_HEADERS
  <algorithm> <array> <cmath> <cstddef> <cstdint> <filesystem> <functional> <map>
  <memory> <optional> <stdexcept> <string> <string_view> <utility> <vector>
  <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>)

# Strict warnings for every target of ours.
function(vakhum_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
endfunction()

# The example trial is compiled into the library so that `vakhum demo` runs
# with no file to download or install.
set(VAKHUM_EXAMPLE_PGD ${CMAKE_CURRENT_SOURCE_DIR}/data/example/vakhum_example-walking.pgd)
set(VAKHUM_EXAMPLE_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/example_trial_text.cpp)
add_custom_command(
  OUTPUT ${VAKHUM_EXAMPLE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${VAKHUM_EXAMPLE_PGD} -DOUTPUT=${VAKHUM_EXAMPLE_CPP}
          -DSYMBOL=example_trial_text -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${VAKHUM_EXAMPLE_PGD} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the example PGD trial")

# The website's markdown renderer (server/markdown_html.h): Debian libcmark-gfm-dev, -extensions-dev.
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)

add_library(vakhum
  src/geometry/rotation_vector.cpp
  src/geometry/quaternion.cpp
  src/geometry/axis_rotation.cpp
  src/geometry/rigid_transform.cpp
  src/geometry/point_triangle_distance.cpp
  src/geometry/triangle_intersection.cpp
  src/geometry/aabb_tree.cpp
  src/surface/mesh_topology.cpp
  src/surface/mesh_checks.cpp
  src/surface/mesh_summary.cpp
  src/surface/mesh_json.cpp
  src/surface/mesh_distance.cpp
  src/io/parse_error.cpp
  src/io/loadable_module.cpp
  src/io/ascii_case.cpp
  src/io/atomic_output.cpp
  src/io/mapped_file.cpp
  src/io/text_scanner.cpp
  src/io/number_format.cpp
  src/io/gzip.cpp
  src/io/xml_text.cpp
  src/io/zip_archive.cpp
  src/io/zip_writer.cpp
  src/io/input_file.cpp
  src/io/sha256.cpp
  src/io/glb_writer.cpp
  src/io/progress_text.cpp
  src/io/parallel.cpp
  src/kinematics/segment_codes.cpp
  src/kinematics/pgd_reader.cpp
  src/kinematics/pgd_writer.cpp
  src/kinematics/trial.cpp
  src/kinematics/anatomical_segment.cpp
  src/kinematics/reference_posture.cpp
  src/kinematics/segment_motion.cpp
  src/kinematics/example_trial.cpp
  src/kinematics/simulation.cpp
  src/kinematics/pose_table.cpp
  src/kinematics/missing_motion.cpp
  src/kinematics/smoothing.cpp
  src/kinematics/jcs_angles.cpp
  src/kinematics/segment_anatomical_frame.cpp
  src/kinematics/joint_angles.cpp
  src/kinematics/joint_angles_csv.cpp
  src/kinematics/joint_angles_json.cpp
  src/kinematics/joint_angle_plot.cpp
  src/kinematics/trc.cpp
  src/kinematics/opensim_storage.cpp
  src/kinematics/joint_angles_storage.cpp
  src/kinematics/joint_angles_file.cpp
  src/landmarks/landmark_table.cpp
  src/landmarks/landmark_table_reader.cpp
  src/landmarks/landmark_table_writer.cpp
  src/landmarks/anatomical_frame.cpp
  src/landmarks/anatomical_frame_json.cpp
  src/landmarks/reframe.cpp
  src/landmarks/reorder.cpp
  src/landmarks/table_frame.cpp
  src/surface/decimate.cpp
  src/surface/mesh_glb.cpp
  src/surface/decimate_shells.cpp
  src/surface/model_resolution.cpp
  src/surface/tri_mesh.cpp
  src/surface/stl_reader.cpp
  src/surface/stl_writer.cpp
  src/surface/obj.cpp
  src/surface/ply.cpp
  src/surface/mesh_io.cpp
  src/surface/surf_reader.cpp
  src/surface/surf_writer.cpp
  src/surface/triangulate_polygon.cpp
  src/surface/vrml_lexer.cpp
  src/surface/vrml_scene.cpp
  src/surface/vrml_primitives.cpp
  src/surface/vrml_reader.cpp
  src/surface/vrml_writer.cpp
  src/imaging/volume.cpp
  src/imaging/voxel_allocator.cpp
  src/imaging/dicom_module.cpp
  src/imaging/dicom_scan.cpp
  src/imaging/ct_dataset.cpp
  src/imaging/ct_input.cpp
  src/imaging/volume_stacking.cpp
  src/imaging/volume_sampler.cpp
  src/imaging/volume_resampling.cpp
  src/imaging/volume_file.cpp
  src/imaging/reslice.cpp
  src/imaging/window_level.cpp
  src/imaging/png_writer.cpp
  src/imaging/slice_preview.cpp
  src/imaging/nrrd_reader.cpp
  src/imaging/nrrd_writer.cpp
  src/imaging/nifti_reader.cpp
  src/imaging/nifti_writer.cpp
  src/imaging/slice_overlay.cpp
  src/imaging/contour_output.cpp
  src/imaging/rgb_image.cpp
  src/imaging/tiff_writer.cpp
  src/imaging/raster_text.cpp
  src/imaging/find_fiducials.cpp
  src/imaging/fiducial_table.cpp
  src/surface/plane_section.cpp
  src/skeleton/alignment.cpp
  src/skeleton/assemble_skeleton.cpp
  src/skeleton/fiducial_alignment.cpp
  src/skeleton/registration_table.cpp
  src/skeleton/bone_names.cpp
  src/skeleton/bone_outputs.cpp
  src/skeleton/bone_registration.cpp
  src/skeleton/skeleton_vrml.cpp
  src/surface/convex_hull.cpp
  src/skeleton/segment_mesh.cpp
  src/skeleton/animation.cpp
  src/skeleton/animation_file.cpp
  src/skeleton/hanim_vrml.cpp
  src/skeleton/x3d.cpp
  src/skeleton/gltf.cpp
  src/skeleton/scene_walk.cpp
  src/skeleton/trial_animation.cpp
  src/skeleton/full_skeleton.cpp
  src/skeleton/bake.cpp
  src/database/name_facts.cpp
  src/database/entry_content.cpp
  src/database/catalog.cpp
  src/database/sqlite_catalog.cpp
  src/database/text_search.cpp
  src/database/index_repository.cpp
  src/database/entry_dataset.cpp
  src/database/subject_inputs.cpp
  src/database/read_entry.cpp
  src/database/trial_preview.cpp
  src/database/landmarks_preview.cpp
  src/database/skeleton_preview.cpp
  src/fe/fe_mesh.cpp
  src/fe/element_geometry.cpp
  src/fe/bone_density.cpp
  src/fe/material_binning.cpp
  src/fe/bonemat.cpp
  src/fe/bonemat_parameters.cpp
  src/fe/align_fe_mesh.cpp
  src/fe/fe_colours.cpp
  src/fe/fe_render.cpp
  src/fe/fe_preview.cpp
  src/fe/fe_text.cpp
  src/fe/fe_mesh_io.cpp
  src/fe/patran_neutral.cpp
  src/fe/nastran.cpp
  src/fe/ansys_deck.cpp
  src/fe/ansys_apdl.cpp
  src/fe/ansys_cdb.cpp
  src/fe/abaqus_inp.cpp
  src/fe/vtu.cpp
  src/synthetic/anatomy.cpp
  src/synthetic/demo_tour.cpp
  src/synthetic/signed_distance.cpp
  src/synthetic/subject_folder.cpp
  src/synthetic/subject_tables.cpp
  src/synthetic/synthetic_ct.cpp
  src/synthetic/write_subject.cpp
  src/fe/element_quality.cpp
  src/fe/hex_mesh.cpp
  src/fe/fe_boundary_faces.cpp
  src/fe/mesh_quality.cpp
  src/fe/fe_info_json.cpp
  src/surface/inside_grid.cpp
  src/imaging/line_chart.cpp
  src/imaging/isosurface.cpp
  src/surface/component_selection.cpp
  src/surface/taubin_smoothing.cpp
  src/synthetic/gait_trial.cpp
  src/io/zip_stream_writer.cpp
  src/server/http_semantics.cpp
  src/server/http_server.cpp
  src/server/preview_cache.cpp
  src/server/site.cpp
  src/server/routes.cpp
  src/server/api_routes.cpp
  src/server/static_routes.cpp
  src/server/preview_routes.cpp
  src/server/trial_routes.cpp
  src/server/markdown_html.cpp
  src/server/site_pages.cpp
  src/server/page_routes.cpp
  ${VAKHUM_EXAMPLE_CPP}
)
add_library(vakhum::vakhum ALIAS vakhum)
target_include_directories(vakhum PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# nlohmann_json is public: the catalog entries carry their figures as JSON.
target_link_libraries(vakhum PUBLIC Eigen3::Eigen Threads::Threads ZLIB::ZLIB nlohmann_json::nlohmann_json)
target_link_libraries(vakhum PRIVATE PNG::PNG PkgConfig::LIBZIP SQLite::SQLite3 OpenSSL::Crypto TIFF::TIFF
                                     PkgConfig::CMARK_GFM
                                     ${FREETYPE_LIBRARIES} ${CMAKE_DL_LIBS})
# FreeType's headers only where they are used, so that their include folders
# do not change the command line (and the ccache key) of every source.
set_source_files_properties(src/imaging/raster_text.cpp PROPERTIES
                            INCLUDE_DIRECTORIES "${FREETYPE_INCLUDE_DIRS}"
                            COMPILE_DEFINITIONS VAKHUM_FONT_FILE="${VAKHUM_FONT_FILE}")
# Where the website finds its front end (web/) and the docs it renders:
# the sources' in a build tree, the installation's otherwise (server/site.h).
set_source_files_properties(src/server/site.cpp PROPERTIES COMPILE_DEFINITIONS
  "VAKHUM_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\";VAKHUM_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/vakhum\"")
target_link_libraries(vakhum PRIVATE Boost::headers)
vakhum_strict_warnings(vakhum)
set_target_properties(vakhum PROPERTIES UNITY_BUILD ${VAKHUM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 16)
# The static library goes into shared objects: the modules below and the
# Python module. Without semantic interposition the compiler still inlines
# and calls directly as it does for the executable.
set_target_properties(vakhum PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(vakhum PRIVATE -fno-semantic-interposition)

# The loadable modules (src/io/loadable_module.h, docs/building.md): GDCM and
# libpqxx cost some 25 ms at every start-up (GDCM's dictionaries, libpq's
# Kerberos, LDAP and GnuTLS), so they are loaded when DICOM or a PostgreSQL
# catalog is first used. Each module holds its sources and the parts of the
# static library they call, its symbols hidden but for its entry function;
# it is looked for in this build folder or the installed $libdir/vakhum.
set(VAKHUM_INSTALL_MODULE_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/vakhum)
set_source_files_properties(src/io/loadable_module.cpp PROPERTIES COMPILE_DEFINITIONS
  "VAKHUM_BUILD_MODULE_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";VAKHUM_INSTALL_MODULE_DIR=\"${VAKHUM_INSTALL_MODULE_DIR}\";VAKHUM_INSTALL_MODULE_SUBDIR=\"${CMAKE_INSTALL_LIBDIR}/vakhum\"")
target_compile_definitions(vakhum PRIVATE VAKHUM_VERSION="${PROJECT_VERSION}")
# The forwarders define the module's public functions again: kept out of the
# unity batches, so that a module never links them for another symbol.
set_source_files_properties(src/imaging/dicom_module.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
function(vakhum_module name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${name} PRIVATE VAKHUM_VERSION="${PROJECT_VERSION}")
  target_compile_options(${name} PRIVATE -fno-semantic-interposition)
  target_link_libraries(${name} PRIVATE vakhum)
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  vakhum_strict_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/vakhum)
endfunction()
vakhum_module(vakhum_dicom
  src/imaging/dicom_screen.cpp
  src/imaging/dicom_header.cpp
  src/imaging/dicom_pixels.cpp
  src/imaging/dicom_series_writer.cpp
  src/imaging/dicom_module_entry.cpp)
target_link_libraries(vakhum_dicom PRIVATE gdcmMSFF)
vakhum_module(vakhum_postgres src/database/postgres_catalog.cpp)
target_link_libraries(vakhum_postgres PRIVATE ${LIBPQXX_LINK_LIBRARIES})
target_include_directories(vakhum_postgres PRIVATE ${LIBPQXX_INCLUDE_DIRS})

add_executable(vakhum_cli
  cli/main.cpp
  cli/rotation_command.cpp
  cli/pgd_command.cpp
  cli/pgd_angles_command.cpp
  cli/pgd_export_command.cpp
  cli/demo_command.cpp
  cli/mesh_command.cpp
  cli/mesh_info_command.cpp
  cli/mesh_convert_command.cpp
  cli/landmarks_command.cpp
  cli/ct_command.cpp
  cli/ct_surface_command.cpp
  cli/ct_fiducials_command.cpp
  cli/skeleton_command.cpp
  cli/skeleton_align_command.cpp
  cli/animate_command.cpp
  cli/db_command.cpp
  cli/fe_command.cpp
  cli/fe_convert_command.cpp
  cli/fe_mesh_command.cpp
  cli/fe_render_command.cpp
  cli/fe_map_command.cpp
  cli/serve_command.cpp
)
set_target_properties(vakhum_cli PROPERTIES OUTPUT_NAME vakhum)
target_link_libraries(vakhum_cli PRIVATE vakhum::vakhum CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(vakhum_cli vakhum_dicom vakhum_postgres)  # loaded at run time
vakhum_strict_warnings(vakhum_cli)
target_precompile_headers(vakhum_cli PRIVATE ${VAKHUM_PRECOMPILED_HEADERS} <CLI/CLI.hpp>)
set_target_properties(vakhum_cli PROPERTIES UNITY_BUILD ${VAKHUM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)

# cmake --install: the command on PATH, and what `vakhum serve` reads at run
# time from $prefix/share/vakhum (server/site.h): the front end with the npm
# packages' files its pages import, and the docs it renders.
install(TARGETS vakhum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vakhum/web OPTIONAL
        PATTERN node_modules EXCLUDE PATTERN package.json EXCLUDE PATTERN package-lock.json EXCLUDE)
foreach(vendored three/build three/examples/jsm uplot/dist)
  install(DIRECTORY web/node_modules/${vendored}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vakhum/web/node_modules/${vendored}
          OPTIONAL)
endforeach()
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vakhum/docs FILES_MATCHING PATTERN "*.md")

if(VAKHUM_PYTHON)
  add_subdirectory(python)
endif()

if(VAKHUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VAKHUM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VAKHUM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
