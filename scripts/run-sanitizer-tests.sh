#!/usr/bin/env bash
# The sanitizer stage of the test suite (README, "Sanitizers, fuzzing and
# random parameters"): Core and its tests alone (CLOTH_CORE_ONLY), built with
# AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer
# (CLOTH_SANITIZE) at -O1 into ${ASAN_BUILD_DIR:-build-asan}, then under ctest
# the Core tests less the long physics runs below, the fuzz targets (15 s
# each) and the randomized parameter test (3000 cases). Any sanitizer report
# ends its test with a failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${ASAN_BUILD_DIR:-build-asan}
# -O1 -g without NDEBUG: readable reports, and Eigen's index checks on.
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" \
  -DCLOTH_CORE_ONLY=ON -DCLOTH_SANITIZE=ON
cmake --build "$build_dir" --parallel "$(nproc)"

# Left out: the long physics runs, 28 of the 204 Core tests, each 17 s or more
# under the sanitizers (the first 19 took 1175 s of CPU together, measured on
# 2 cores shared with another build; the soak run and the explicit thin folds are 6-10 s in Release). The 176
# kept exercise every Core source file. What the runs left out add over them
# is simulated time, not code: the same steps over seconds of simulated drape.
# The main stage runs all of them, in Release.
slow=(
  'Core\.ImplicitEulerNewton\.HangingCottonMatchesAFineReferenceWithin5mm'  # 357 s
  'Core\.Drape\.CusickTest(CottonDrapesLessThanWoolWithNodes|ReadsTheDrapeOnceItHasStoppedMoving)'  # 189 s, 41 s
  'Core\.Multigrid\.IterationsPerNewtonIterationDoNotGrowWithTheGrid'  # 74 s
  'Core\.HangingCloth\.DefaultClothAfterOneSecond'  # 66 s
  # 11 of the 12 ten-second runs (18 to 66 s each); Cusick with cotton (8 s) is kept.
  'TenSecondsAtTheDefaults\..*/(Hanging|SphereDrape|Cusick_custom|Cusick_wool)'
  'Core\.Integrators\.(SemiImplicitRunsStiffCottonWithSteps20TimesTheExplicitLimit|EnergyWithoutDissipationOver10000Steps)'  # 35 s, 24 s
  'Core\.WaveScene\.ReturnsFlatWithoutHysteresisAndStaysDeformedWithIt'  # 21 s
  'Core\.Soak\.SphereDrapeStaysBoundedForManySteps'  # 10^4 Newton steps: 10 s in Release
  # The thin fold with the explicit methods (6-10 s each in Release); the
  # semi-implicit and Newton folds and the explicit retry test are kept.
  'ThinFold\..*/(ExplicitEuler|Leapfrog|RK4)'
  # TR-BDF2's drape against explicit Euler (240 000 explicit steps: 40 s in
  # Release), its 1- and 2-thread sphere drapes (8 s), and its whip and thin
  # fold (347 s and 65 s under the sanitizers: its error control takes short
  # steps there); its wave, rejection, drop and checkpoint tests are kept.
  'Core\.TrBdf2\.(ADampedCottonDrapeReadsTheExplicitReferenceWhereBackwardEulerDoesNot|ResultDoesNotDependOnThreadCount)'
  '(Whip|ThinFold)\..*/TRBDF2'
  # The cantilever's convergence study against the elastica (12 strips to 96
  # segments, 15 s in Release); the cantilever's Peirce and refusal tests are kept.
  'Core\.Cantilever\.DroopConvergesAtSecondOrderToTheHeavyElastica'
)
exclude=$(IFS='|'; echo "${slow[*]}")

# halt_on_error: the first report ends the process (UBSan otherwise goes on);
# detect_leaks: LeakSanitizer runs at exit (it works here under the
# container's ptrace settings).
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:check_initialization_order=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export OMP_NUM_THREADS=1
export CLOTH_RANDOM_PARAMETER_CASES=3000
cd "$build_dir"
ctest --output-on-failure --timeout 900 -j "$(nproc)" -E "$exclude"
