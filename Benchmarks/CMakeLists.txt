# Google Benchmark targets (built, never run by ctest): see README, "Performance".
find_package(benchmark REQUIRED)
add_executable(BenchHangingCloth BenchHangingCloth.cxx)
target_link_libraries(BenchHangingCloth PRIVATE ClothCore benchmark::benchmark OpenMP::OpenMP_CXX)
