# Google Benchmark kernels of the PGD kinematics (issue "Speed").
# Built only with -DVAKHUM_BUILD_BENCH=ON; see bench/README.md.
find_package(benchmark REQUIRED)

add_executable(vakhum_bench pgd_kernels.cpp ct_kernels.cpp mesh_distance_bench.cpp stl_bench.cpp writer_kernels.cpp)
target_link_libraries(vakhum_bench PRIVATE vakhum::vakhum benchmark::benchmark)
vakhum_strict_warnings(vakhum_bench)

# One timed STL read or write with its peak RSS, for bench/stl_bench.py.
add_executable(stl_read_bench stl_read_bench.cpp)
target_link_libraries(stl_read_bench PRIVATE vakhum::vakhum)
vakhum_strict_warnings(stl_read_bench)

# The meshoptimizer peer (meshopt_simplify) of bench/decimate_bench.py.
find_package(meshoptimizer REQUIRED)
add_executable(meshopt_decimate meshopt_decimate.cpp)
target_link_libraries(meshopt_decimate PRIVATE vakhum::vakhum meshoptimizer::meshoptimizer)
vakhum_strict_warnings(meshopt_decimate)

# One timed bake (Eq. 9 then Eq. 4 for every vertex at every frame), for bench/bake_bench.py.
add_executable(bake_driver bake_driver.cpp)
target_link_libraries(bake_driver PRIVATE vakhum::vakhum)
vakhum_strict_warnings(bake_driver)

# The hexahedral meshing table (hex_mesh at levels 1-6 with fe_quality), see bench/README.md.
add_executable(fe_mesh_bench fe_mesh_bench.cpp)
target_link_libraries(fe_mesh_bench PRIVATE vakhum::vakhum)
vakhum_strict_warnings(fe_mesh_bench)

# One timed isosurface (marching cubes) of a NRRD volume, for bench/ct_surface_bench.py.
add_executable(ct_surface_driver ct_surface_driver.cpp)
target_link_libraries(ct_surface_driver PRIVATE vakhum::vakhum)
vakhum_strict_warnings(ct_surface_driver)

# The library's time for read_pgd + Eq. 5 of every segment, the baseline of
# the Python module's overhead in bench/python_bench.py.
add_executable(poses_driver poses_driver.cpp)
target_link_libraries(poses_driver PRIVATE vakhum::vakhum)
vakhum_strict_warnings(poses_driver)
