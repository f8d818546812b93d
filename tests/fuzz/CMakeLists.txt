# The libFuzzer harnesses, one per reader (VAKHUM_FUZZ=ON, clang; the whole
# build is under ASan + UBSan, see the top-level CMakeLists.txt).
# scripts/fuzz.sh builds and runs them; `scripts/fuzz.sh --replay` runs the
# minimised crashes of tests/fuzz/regressions/<harness>/ once, which CTest
# does here as the tests labelled fuzz-regression.
set(VAKHUM_FUZZ_HARNESSES
  pgd stl surf vrml obj ply landmark_table registration_table alignment
  nrrd nifti dicom zip name_facts fe fiducial_table)

foreach(harness IN LISTS VAKHUM_FUZZ_HARNESSES)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_link_libraries(fuzz_${harness} PRIVATE vakhum::vakhum)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  vakhum_strict_warnings(fuzz_${harness})
  add_test(NAME fuzz_regression_${harness}
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh --replay --build ${PROJECT_BINARY_DIR} ${harness})
  # 77: the harness is in VAKHUM_FUZZ_SKIP (a known defect being fixed).
  set_tests_properties(fuzz_regression_${harness} PROPERTIES LABELS fuzz-regression SKIP_RETURN_CODE 77)
endforeach()

# Valid seed inputs in every encoding, written with the library's writers.
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE vakhum::vakhum gdcmMSFF PkgConfig::LIBZIP)
vakhum_strict_warnings(fuzz_seeds)

# What scripts/fuzz.sh builds to fuzz: the library, the harnesses and the seed writer.
add_custom_target(fuzz_harnesses)
add_dependencies(fuzz_harnesses fuzz_seeds vakhum_dicom vakhum_postgres)  # the modules: loaded at run time
foreach(harness IN LISTS VAKHUM_FUZZ_HARNESSES)
  add_dependencies(fuzz_harnesses fuzz_${harness})
endforeach()
