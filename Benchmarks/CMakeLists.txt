# Google Benchmark targets (built, never run by ctest): see README, "Performance".
find_package(benchmark REQUIRED)
add_executable(BenchHangingCloth BenchHangingCloth.cxx)
target_link_libraries(BenchHangingCloth PRIVATE ClothCore benchmark::benchmark)
add_executable(BenchCollisions BenchCollisions.cxx)
target_link_libraries(BenchCollisions PRIVATE ClothCore benchmark::benchmark)
# The test meshes (Testing/Core/TestMeshes.h).
target_include_directories(BenchCollisions PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
