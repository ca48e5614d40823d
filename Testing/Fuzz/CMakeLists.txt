# Seeded mutation fuzzing of Core's readers (README, "Sanitizers, fuzzing and
# random parameters"): one executable per reader, each run by ctest for a time
# budget. The sanitizer build (CLOTH_SANITIZE) is where they find memory
# errors; CI runs them there.
add_library(ClothFuzzSupport STATIC
  FuzzDriver.cxx MaterialChecks.cxx MeshCase.cxx ReaderTarget.cxx TextMutator.cxx Watchdog.cxx)
target_link_libraries(ClothFuzzSupport PUBLIC ClothCore Threads::Threads)
target_compile_options(ClothFuzzSupport PRIVATE -Wall -Wextra)

if (CLOTH_SANITIZE)
  set(cloth_fuzz_default_seconds 15)
else ()
  # Outside the sanitizer build only a short run: that the targets work.
  set(cloth_fuzz_default_seconds 3)
endif ()
set(CLOTH_FUZZ_SECONDS ${cloth_fuzz_default_seconds} CACHE STRING "Time budget of each fuzz target in ctest, s")
set(CLOTH_FUZZ_SEED 1 CACHE STRING "Seed of the fuzz targets in ctest")

foreach (target IN ITEMS FuzzMaterialFile FuzzFabricTable FuzzKesLoop FuzzMeshObstacle)
  add_executable(${target} ${target}.cxx)
  target_link_libraries(${target} PRIVATE ClothFuzzSupport)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE "CLOTH_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
  add_test(NAME Fuzz.${target}
    COMMAND ${target} --seconds ${CLOTH_FUZZ_SECONDS} --seed ${CLOTH_FUZZ_SEED}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  # The budget, the last input's bound and the start.
  math(EXPR timeout "${CLOTH_FUZZ_SECONDS} + 30")
  set_tests_properties(Fuzz.${target} PROPERTIES TIMEOUT ${timeout})
endforeach ()

# The randomized parameter test (TestRandomParameters.cxx; its environment
# variables set the case count, the seed and the time bound of a case).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(ClothRandomParameterTests TestRandomParameters.cxx RandomProperties.cxx FrontEndInputs.cxx)
target_link_libraries(ClothRandomParameterTests PRIVATE ClothFuzzSupport GTest::gtest_main)
target_compile_options(ClothRandomParameterTests PRIVATE -Wall -Wextra)
target_compile_definitions(ClothRandomParameterTests PRIVATE "CLOTH_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
gtest_discover_tests(ClothRandomParameterTests TEST_PREFIX "Fuzz." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 1200)
