find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(vakhum_tests
  geometry/rotation_vector.tests.cpp
  geometry/rigid_transform.tests.cpp
  io/ascii_case.tests.cpp
  io/number_format.tests.cpp
  io/text_scanner.tests.cpp
  geometry/point_triangle_distance.tests.cpp
  geometry/triangle_intersection.tests.cpp
  geometry/aabb_tree.tests.cpp
  surface/mesh_checks.tests.cpp
  surface/mesh_json.tests.cpp
  surface/mesh_distance.tests.cpp
  kinematics/pgd.tests.cpp
  kinematics/segment_motion.tests.cpp
  kinematics/example_trial.tests.cpp
  kinematics/smoothing.tests.cpp
  kinematics/joint_angles.tests.cpp
  kinematics/trc.tests.cpp
  kinematics/opensim_storage.tests.cpp
  imaging/line_chart.tests.cpp
  landmarks/landmark_table.tests.cpp
  landmarks/anatomical_frame.tests.cpp
  landmarks/reorder.tests.cpp
  kinematics/segment_codes.tests.cpp
  surface/surf.tests.cpp
  surface/vrml.tests.cpp
  surface/stl.tests.cpp
  surface/obj_ply.tests.cpp
  surface/mesh_io.tests.cpp
  surface/decimate.tests.cpp
  surface/mesh_glb.tests.cpp
  surface/model_resolution.tests.cpp
  surface/plane_section.tests.cpp
  imaging/ct_dataset.tests.cpp
  imaging/ct_input.tests.cpp
  imaging/dicom_pixels.tests.cpp
  imaging/reslice.tests.cpp
  imaging/volume_io.tests.cpp
  imaging/volume_sampler.tests.cpp
  imaging/find_fiducials.tests.cpp
  skeleton/alignment.tests.cpp
  skeleton/animation_file.tests.cpp
  skeleton/fiducial_alignment.tests.cpp
  imaging/fiducial_table.tests.cpp
  skeleton/registration.tests.cpp
  skeleton/bone_names.tests.cpp
  skeleton/bake.tests.cpp
  skeleton/animation.tests.cpp
  skeleton/hanim_vrml.tests.cpp
  skeleton/x3d.tests.cpp
  skeleton/gltf.tests.cpp
  skeleton/scene_walk.tests.cpp
  database/name_facts.tests.cpp
  database/catalog.tests.cpp
  database/entry_dataset.tests.cpp
  database/text_search.tests.cpp
  server/http_semantics.tests.cpp
  server/preview_cache.tests.cpp
  io/zip_stream_writer.tests.cpp
  io/zip_archive.tests.cpp
  io/zip_writer.tests.cpp
  imaging/dicom_series_writer.tests.cpp
  io/input_file.tests.cpp
  io/atomic_output.tests.cpp
  io/progress_text.tests.cpp
  io/parallel.tests.cpp
  imaging/reader_limits.tests.cpp
  surface/vrml_limits.tests.cpp
  fe/element_geometry.tests.cpp
  fe/bone_density.tests.cpp
  fe/material_binning.tests.cpp
  fe/bonemat.tests.cpp
  fe/bonemat_parameters.tests.cpp
  fe/fe_map_command.tests.cpp
  fe/align_fe_mesh.tests.cpp
  fe/fe_render.tests.cpp
  fe/fe_preview.tests.cpp
  database/entry_content.tests.cpp
  database/previews.tests.cpp
  imaging/picture_output.tests.cpp
  fe/fe_formats_round_trip.tests.cpp
  fe/fe_formats_decks.tests.cpp
  fe/element_quality.tests.cpp
  synthetic/anatomy.tests.cpp
  synthetic/synthetic_ct.tests.cpp
  synthetic/subject.tests.cpp
  synthetic/subject_folder.tests.cpp
  fe/hex_mesh.tests.cpp
  fe/mesh_quality.tests.cpp
  fe/fe_info_json.tests.cpp
  surface/inside_grid.tests.cpp
  imaging/isosurface.tests.cpp
  surface/component_selection.tests.cpp
  surface/taubin_smoothing.tests.cpp
  synthetic/gait_trial.tests.cpp
  server/site_pages.tests.cpp
)
add_dependencies(vakhum_tests vakhum_dicom vakhum_postgres)  # loaded at run time
target_link_libraries(vakhum_tests PRIVATE vakhum::vakhum GTest::gtest GTest::gtest_main
                                           gdcmMSFF PNG::PNG)  # the CT tests write DICOM fixtures, read PNGs
target_link_libraries(vakhum_tests PRIVATE nlohmann_json::nlohmann_json)  # the glTF tests read the JSON chunk
target_link_libraries(vakhum_tests PRIVATE PkgConfig::LIBZIP)  # the zip tests build their archives with libzip
target_link_libraries(vakhum_tests PRIVATE SQLite::SQLite3)  # the catalog tests check the SQLite file itself
# The PostgreSQL catalog's tests make a database of their own (test_support/postgres.h).
target_link_libraries(vakhum_tests PRIVATE ${LIBPQXX_LINK_LIBRARIES})
# VAKHUM_TEST_DATA_DIR: the guide's tables and worked examples, typed into
# tests/data (see its README.md); VAKHUM_SEED_DIR: the guide's text, read only
# by the conformance checks of the printed-layout readers.
target_compile_definitions(vakhum_tests PRIVATE
  VAKHUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VAKHUM_SEED_DIR="${CMAKE_SOURCE_DIR}/../shared/seed"
  VAKHUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VAKHUM_CLI="$<TARGET_FILE:vakhum_cli>")
vakhum_strict_warnings(vakhum_tests)
target_precompile_headers(vakhum_tests PRIVATE ${VAKHUM_PRECOMPILED_HEADERS} <gtest/gtest.h>)
# A unity build, as the library's and the CLI's (8 sources a batch: 38 s
# instead of 75 s for 8 of them at -O3), so no two test sources give one
# name to different things (docs/building.md).
set_target_properties(vakhum_tests PROPERTIES UNITY_BUILD ${VAKHUM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
# One CTest test per GoogleTest case; under the sanitizers (VAKHUM_FUZZ) a
# process takes about half a second to start, so there the cases run in
# shards of one process each instead (GoogleTest's GTEST_TOTAL_SHARDS).
function(vakhum_gtest_tests target shards)
  if(VAKHUM_FUZZ)
    math(EXPR last "${shards} - 1")
    foreach(shard RANGE ${last})
      add_test(NAME ${target}_shard_${shard} COMMAND ${target})
      set_tests_properties(${target}_shard_${shard} PROPERTIES ${ARGN} TIMEOUT 1800
                           ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${shard}")
    endforeach()
  else()
    if(ARGN)
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARGN})
    else()
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endfunction()
vakhum_gtest_tests(vakhum_tests 6)

# Files from other projects (../shared/reference, see its SOURCES.md); the
# tests skip themselves when it is absent, and fail instead when CI=true
# (tests/test_support/skip.h).
add_executable(vakhum_conformance_tests
  conformance/surf_vrml_conformance.tests.cpp
  conformance/stl_conformance.tests.cpp
  conformance/mesh_checks_conformance.tests.cpp
  conformance/decimate_conformance.tests.cpp
  conformance/dicom_conformance.tests.cpp
  conformance/skeleton_conformance.tests.cpp
  conformance/entry_content_conformance.tests.cpp
  conformance/fe_formats_conformance.tests.cpp
  conformance/fe_mesh_conformance.tests.cpp
)
target_link_libraries(vakhum_conformance_tests PRIVATE vakhum::vakhum GTest::gtest GTest::gtest_main)
add_dependencies(vakhum_conformance_tests vakhum_dicom vakhum_postgres)  # loaded at run time
target_compile_definitions(vakhum_conformance_tests PRIVATE
  VAKHUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VAKHUM_SEED_DIR="${CMAKE_SOURCE_DIR}/../shared/seed"
  VAKHUM_REFERENCE_DIR="${CMAKE_SOURCE_DIR}/../shared/reference")
vakhum_strict_warnings(vakhum_conformance_tests)
target_precompile_headers(vakhum_conformance_tests PRIVATE ${VAKHUM_PRECOMPILED_HEADERS} <gtest/gtest.h>)
set_target_properties(vakhum_conformance_tests PROPERTIES UNITY_BUILD ${VAKHUM_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
vakhum_gtest_tests(vakhum_conformance_tests 2 LABELS conformance)

# The command line, driven as a user drives it.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.sh)
add_test(NAME cli_db COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/db_cli_tests.sh)
# The PostgreSQL catalog: VAKHUM_TEST_POSTGRES names the cluster
# (scripts/test.sh starts one); exit 77 is a skip without it (not with CI=true).
add_test(NAME cli_catalog_postgres COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/catalog_postgres_cli_tests.sh)
set_tests_properties(cli_catalog_postgres PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME cli_serve COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_cli_tests.sh)
add_test(NAME cli_previews COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/preview_cli_tests.sh)
add_test(NAME cli_serve_previews COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_previews_cli_tests.sh)
add_test(NAME cli_serve_postgres COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_TEST_CATALOG=postgres bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_cli_tests.sh)
set_tests_properties(cli_serve_postgres PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_mesh_info_quick COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh_info_quick_cli_tests.sh)
set_tests_properties(cli_mesh_info_quick PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_fe COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_EXAMPLE=${CMAKE_SOURCE_DIR}/data/example/vakhum_example-hexa.bdf
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fe_cli_tests.sh)
add_test(NAME cli_fe_mesh COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_SPHERE=${CMAKE_SOURCE_DIR}/data/example/vakhum_example-sphere.stl
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fe_mesh_cli_tests.sh)
add_test(NAME cli_fe_pictures COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_EXAMPLE=${CMAKE_SOURCE_DIR}/data/example/vakhum_example-hexa.bdf
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fe_picture_cli_tests.sh)
add_test(NAME cli_pgd_angles COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_EXAMPLE_PGD=${CMAKE_SOURCE_DIR}/data/example/vakhum_example-walking.pgd
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pgd_angles_cli_tests.sh)
add_test(NAME cli_opensim COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_EXAMPLE_PGD=${CMAKE_SOURCE_DIR}/data/example/vakhum_example-walking.pgd
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/opensim_cli_tests.sh)
add_test(NAME cli_ct_surface COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/ct_surface_cli_tests.sh)
add_test(NAME cli_ct_volume COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/ct_volume_cli_tests.sh)
set_tests_properties(cli_ct_surface cli_ct_volume PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_fiducials COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fiducials_cli_tests.sh)
add_test(NAME cli_skeleton_assemble COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/skeleton_assemble_cli_tests.sh)
set_tests_properties(cli_skeleton_assemble PROPERTIES SKIP_RETURN_CODE 77)

# The website in a real browser (docs/website.md, "Browser tests"): node drives
# Debian's chromium through playwright-core (web/node_modules, npm ci from
# web/package-lock.json) against a `vakhum serve` on a free loopback port
# over the synthetic subject written into the build folder. Skipped without
# chromium, node or node_modules, failed instead when CI=true. One at a
# time (each starts a browser and a server); screenshots in tests/browser/.
set(VAKHUM_BROWSER_TREE ${CMAKE_CURRENT_BINARY_DIR}/browser/subject901)
# The binary that writes that subject (and cli_demo's second copy): this
# build's, unless VAKHUM_TREE_WRITER names another. The sanitized build
# (scripts/fuzz.sh) names the Release build's: the writer's arithmetic takes
# 20 times longer under ASan + UBSan; its code runs there in the unit tests.
set(VAKHUM_TREE_WRITER "" CACHE FILEPATH "The vakhum binary that writes the tests' synthetic subject (default: this build's)")
if(VAKHUM_TREE_WRITER)
  set(tree_writer ${VAKHUM_TREE_WRITER})
else()
  set(tree_writer $<TARGET_FILE:vakhum_cli>)
endif()
add_test(NAME browser_tree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/write_tree.sh
         $<TARGET_FILE:vakhum_cli> ${VAKHUM_BROWSER_TREE} ${tree_writer})
set_tests_properties(browser_tree PROPERTIES FIXTURES_SETUP browser_tree LABELS browser TIMEOUT 900)
foreach(page home search download mesh fe ct trial landmarks skeleton)
  add_test(NAME browser_${page} COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
           VAKHUM_TREE=${VAKHUM_BROWSER_TREE} VAKHUM_BROWSER_OUT=${CMAKE_CURRENT_BINARY_DIR}/browser
           VAKHUM_WEB_MODULES=${CMAKE_SOURCE_DIR}/web/node_modules
           bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh ${page})
  set_tests_properties(browser_${page} PROPERTIES FIXTURES_REQUIRED browser_tree LABELS browser
                       SKIP_RETURN_CODE 77 RESOURCE_LOCK vakhum_browser TIMEOUT 300)
endforeach()

# vakhum demo on the subject of browser_tree (a copy), which it also writes once more.
add_test(NAME cli_demo COMMAND ${CMAKE_COMMAND} -E env VAKHUM=$<TARGET_FILE:vakhum_cli>
         VAKHUM_WRITER=${tree_writer} VAKHUM_TREE=${VAKHUM_BROWSER_TREE} bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/demo_cli_tests.sh)
set_tests_properties(cli_demo PROPERTIES FIXTURES_REQUIRED browser_tree TIMEOUT 900)

# The Python module (issue 12, docs/python.md): pytest, one CTest test per
# file, against build/python/vakhum. Without the module (no pybind11-dev or
# python3-dev) one test says so: a skip, a failure when CI=true.
if(VAKHUM_PYTHON)
  foreach(name errors geometry pgd pose_table ct skeleton landmarks catalog gil stubs docs mesh fe)
    add_test(NAME python_${name}
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                     VAKHUM=$<TARGET_FILE:vakhum_cli> VAKHUM_TEST_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data
                     VAKHUM_TREE=${VAKHUM_BROWSER_TREE} PYTHONDONTWRITEBYTECODE=1
                     ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(python_${name} PROPERTIES LABELS python TIMEOUT 600)
  endforeach()
  set_tests_properties(python_docs python_ct python_skeleton python_catalog python_gil python_mesh python_fe PROPERTIES
                       FIXTURES_REQUIRED browser_tree)
else()
  add_test(NAME python_module COMMAND sh -c
           "echo 'the Python module is not built (VAKHUM_PYTHON is OFF: pybind11-dev, python3-dev)'; [ \"$CI\" = true ] && exit 1; exit 77")
  set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77 LABELS python)
endif()
