# Google Benchmark targets (built, never run by ctest): see README, "Performance".
find_package(benchmark REQUIRED)
add_executable(BenchHangingCloth BenchHangingCloth.cxx)
target_link_libraries(BenchHangingCloth PRIVATE ClothCore benchmark::benchmark OpenMP::OpenMP_CXX)
add_executable(BenchCollisions BenchCollisions.cxx)
target_link_libraries(BenchCollisions PRIVATE ClothCore benchmark::benchmark OpenMP::OpenMP_CXX)
# The test meshes (Testing/Core/TestMeshes.h).
target_include_directories(BenchCollisions PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
