# pvpython tests: the plugin as a ParaView user scripts it. Run under xvfb-run -a
# (the play test renders).
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
foreach (test IN ITEMS TestClothPlay TestClothBadInput TestClothKesLoop TestClothIntegrators TestClothObstacles
    TestClothDefaultScene TestClothCheckpoint TestClothStudyCases TestClothFabric)
  add_test(NAME Python.${test}
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py" "${CLOTH_PLUGIN_LIBRARY}")
  set_tests_properties(Python.${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
endforeach ()

# The README's first pvpython example prints what the README says it does.
add_test(NAME Python.ReadmeFirstExample
  COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestReadmeExample.py"
    "${CMAKE_SOURCE_DIR}/README.md" "${CLOTH_PLUGIN_LIBRARY}")
set_tests_properties(Python.ReadmeFirstExample PROPERTIES LABELS "example"
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")

# MPI runs (issue 17), 2 ranks. Debian's Open MPI refuses to start as root
# without --allow-run-as-root, and 2 ranks on a machine of fewer cores without
# --oversubscribe; --bind-to none lets the ranks move between the cores the
# other tests ctest runs at once also use. The environment keeps the tests off
# the network: shared memory between the ranks (btl self,vader), the runtime's
# own channel on loopback, and no single-copy (CMA) transfers, which need
# ptrace rights that containers often withhold.
if (NOT MPIEXEC_EXECUTABLE)
  message(FATAL_ERROR "mpiexec not found (FindMPI's MPIEXEC_EXECUTABLE): the MPI tests need Open MPI's "
    "launcher, Debian's openmpi-bin (scripts/install-deps.sh installs it)")
endif ()
set(CLOTH_MPIEXEC "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG} 2)
set(CLOTH_MPI_ENVIRONMENT OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo
  OMPI_MCA_btl_vader_single_copy_mechanism=none)

# The source's pieces under pvbatch on 2 ranks against one process's run
# (Plugin.ClothPieces checks the pieces themselves).
set(pieces_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/pieces")
add_test(NAME Python.ClothPiecesReference
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothPiecesMPI.py"
    "${CLOTH_PLUGIN_LIBRARY}" reference "${pieces_dir}")
set_tests_properties(Python.ClothPiecesReference PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" FIXTURES_SETUP cloth_pieces)
add_test(NAME Python.ClothPiecesMPI
  COMMAND ${CLOTH_MPIEXEC} "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothPiecesMPI.py"
    "${CLOTH_PLUGIN_LIBRARY}" check "${pieces_dir}")
set_tests_properties(Python.ClothPiecesMPI PROPERTIES LABELS "mpi"
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};${CLOTH_MPI_ENVIRONMENT}"
  FIXTURES_REQUIRED cloth_pieces PROCESSORS 2 PASS_REGULAR_EXPRESSION "all checks passed")

# The distributed cloth: the same checks with the explicit integrators, whose
# rows the 2 ranks split between them (HaloExchange.h).
set(distributed_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/pieces-distributed")
add_test(NAME Python.ClothDistributedReference
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothPiecesMPI.py"
    "${CLOTH_PLUGIN_LIBRARY}" reference "${distributed_dir}" distributed)
set_tests_properties(Python.ClothDistributedReference PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" FIXTURES_SETUP cloth_distributed)
add_test(NAME Python.ClothDistributedMPI
  COMMAND ${CLOTH_MPIEXEC} "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothPiecesMPI.py"
    "${CLOTH_PLUGIN_LIBRARY}" check "${distributed_dir}" distributed)
set_tests_properties(Python.ClothDistributedMPI PROPERTIES LABELS "mpi"
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};${CLOTH_MPI_ENVIRONMENT}"
  FIXTURES_REQUIRED cloth_distributed PROCESSORS 2 PASS_REGULAR_EXPRESSION "all checks passed")

# The distributed study: ten cases on one process and on 2 ranks, the same
# table, a bad case reported in its row. A plain-Python driver (not pvpython,
# which is an MPI singleton) launches both.
find_program(SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Python.StudyMPI
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestStudyMPI.py" "${CLOTH_MPIEXEC}"
    "${PVPYTHON_EXECUTABLE}" "${PVBATCH_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Data/examples/study.py"
    "${CMAKE_SOURCE_DIR}/Testing/Data/study/ten-cases.csv" "${CLOTH_PLUGIN_LIBRARY}"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/study")
set_tests_properties(Python.StudyMPI PROPERTIES LABELS "mpi;example"
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};${CLOTH_MPI_ENVIRONMENT}"
  PROCESSORS 2 PASS_REGULAR_EXPRESSION "all checks passed")

# The main job's output (the default scene), small: clothsim writes a series
# and the scene's obstacles, pvpython reads them back.
set(series_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/clothsim")
add_test(NAME Apps.ClothsimWritesSeries
  COMMAND "${CMAKE_COMMAND}"
    -DCOMMAND=$<TARGET_FILE:clothsim>
    "-DARGS=--resolution;17;17;--spacing;0.0625;--duration;0.2;--output-interval;0.05;--quiet;--output;${series_dir}/drape.pvd"
    -DSTDOUT=${series_dir}/summary.json
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunToFile.cmake")
set_tests_properties(Apps.ClothsimWritesSeries PROPERTIES FIXTURES_SETUP clothsim_series)
add_test(NAME Python.TestClothsimOutput
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothsimOutput.py"
    "${series_dir}/drape.pvd" "${series_dir}/summary.json")
set_tests_properties(Python.TestClothsimOutput PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  FIXTURES_REQUIRED clothsim_series)

# clothsim's command line: its JSON line, and clear errors for bad options.
add_test(NAME Apps.ClothsimJson
  COMMAND clothsim --resolution 17 17 --spacing 0.0625 --duration 0.1 --no-output --threads 2 --quiet)
set_tests_properties(Apps.ClothsimJson PROPERTIES PASS_REGULAR_EXPRESSION
  "\"particles\": 289, \"threads\": 2, \"integrator\": \"Implicit Euler \\(Newton\\)\", \"steps\": [1-9][0-9]*, .*\"newton_iterations\": [1-9][0-9]*, .*\"simulated_s\": 0.1, \"wall_s\": [0-9.e-]+, \"particle_steps_per_s\": [0-9.e+]+, .*\"max_strain\": [0-9.e-]+, .*\"min_z\": -?[0-9.e-]+")
# Its JSON stays valid JSON whatever the output path holds: a tab is written \t.
add_test(NAME Apps.ClothsimJsonEscapes
  COMMAND clothsim --resolution 5 5 --duration 0.04 --threads 1 --quiet
    --output "${CMAKE_BINARY_DIR}/Testing/Temporary/clothsim-escape/tab\there \"quoted\".pvd")
set_tests_properties(Apps.ClothsimJsonEscapes PROPERTIES PASS_REGULAR_EXPRESSION
  "\"output\": \"[^\"\t]*tab\\\\there \\\\\"quoted\\\\\"\\.pvd\", ")
add_test(NAME Apps.ClothsimRejectsBadOption COMMAND clothsim --resolution 65 x)
set_tests_properties(Apps.ClothsimRejectsBadOption PROPERTIES PASS_REGULAR_EXPRESSION
  "--resolution expects an integer, got 'x'")
add_test(NAME Apps.ClothsimRejectsBadValue COMMAND clothsim --c0 -5 --no-output --quiet)
set_tests_properties(Apps.ClothsimRejectsBadValue PROPERTIES PASS_REGULAR_EXPRESSION
  "C0 must be a finite number > 0 \\(got -5\\).*the simulation failed")
add_test(NAME Apps.ClothsimRejectsUnknownPreset COMMAND clothsim --preset felt --no-output --quiet)
set_tests_properties(Apps.ClothsimRejectsUnknownPreset PROPERTIES PASS_REGULAR_EXPRESSION
  "unknown preset 'felt' \\(available: cotton, wool, wool-polyester, custom\\)")
# A fabric option with a preset (here the default cotton) runs the Custom fabric
# from the preset's values, says so, and the JSON reports the fabric that ran
# (issue 28: it used to run cotton without a word). Beside a .kes --material,
# which replaces the whole fabric, it is refused.
add_test(NAME Apps.ClothsimFabricOptionWithAPreset
  COMMAND clothsim --k-bending 5 5 --resolution 9 9 --duration 0.04 --no-output --threads 1)
set_tests_properties(Apps.ClothsimFabricOptionWithAPreset PROPERTIES PASS_REGULAR_EXPRESSION
  "--k-bending changes the cotton preset's fabric: running the custom fabric, from cotton's values.*\"fabric\": {\"material\": \"Custom\", \"W_kg_per_m2\": 0\\.12, \"B_gf_cm2_per_cm\": \\[5\\.0, 5\\.0\\], \"2HB_gf_cm_per_cm\": \\[0\\.2, 0\\.2\\], \"G_gf_per_cm_deg\": 1\\.5, \"2HG_gf_per_cm\": 2\\.0, \"C0_J\": 1000\\.0}")
add_test(NAME Apps.ClothsimRejectsFabricOptionBesideKesFile
  COMMAND clothsim --material "${CMAKE_SOURCE_DIR}/Data/materials/wool.kes" --areal-density 0.1 --no-output --quiet)
set_tests_properties(Apps.ClothsimRejectsFabricOptionBesideKesFile PROPERTIES PASS_REGULAR_EXPRESSION
  "--areal-density would be ignored: the \\.kes --material .*wool\\.kes replaces the whole fabric")
add_test(NAME Apps.ClothsimPreset
  COMMAND clothsim --preset wool-polyester --resolution 17 17 --spacing 0.0625 --duration 0.05 --no-output --threads 1 --quiet)
set_tests_properties(Apps.ClothsimPreset PROPERTIES PASS_REGULAR_EXPRESSION "\"simulated_s\": 0.05, ")
# Each integrator by name; the semi-implicit one with each solver reports its
# solves, and an unknown name lists the choices.
foreach(integrator IN ITEMS explicit-euler leapfrog rk4)
  add_test(NAME Apps.ClothsimIntegrator.${integrator}
    COMMAND clothsim --preset cotton --resolution 9 9 --spacing 0.125 --duration 0.05 --integrator ${integrator}
      --no-output --threads 1 --quiet)
  set_tests_properties(Apps.ClothsimIntegrator.${integrator} PROPERTIES PASS_REGULAR_EXPRESSION
    "\"solver_iterations\": 0, .*\"simulated_s\": 0.05, ")
endforeach()
foreach(solver IN ITEMS cg gauss-seidel)
  add_test(NAME Apps.ClothsimIntegrator.semi-implicit-${solver}
    COMMAND clothsim --preset cotton --resolution 9 9 --spacing 0.125 --duration 0.05
      --integrator semi-implicit-euler --solver ${solver} --max-dt 0.01 --no-output --threads 1 --quiet)
  set_tests_properties(Apps.ClothsimIntegrator.semi-implicit-${solver} PROPERTIES PASS_REGULAR_EXPRESSION
    "\"integrator\": \"Semi-Implicit Euler\", \"steps\": [1-9][0-9]?, \"solver_iterations\": [1-9][0-9]*, .*\"simulated_s\": 0.05, ")
endforeach()
add_test(NAME Apps.ClothsimRejectsUnknownIntegrator COMMAND clothsim --integrator verlet)
set_tests_properties(Apps.ClothsimRejectsUnknownIntegrator PROPERTIES PASS_REGULAR_EXPRESSION
  "unknown integrator 'verlet' \\(available: explicit-euler, semi-implicit-euler, leapfrog, rk4, implicit-euler-newton, tr-bdf2\\)")

# The example state files load and run to their last time.
add_test(NAME Python.ExampleStates
  COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestExampleStates.py"
    "${CLOTH_PLUGIN_LIBRARY}" "${CMAKE_SOURCE_DIR}/Data/examples")
set_tests_properties(Python.ExampleStates PROPERTIES LABELS "example"
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" PASS_REGULAR_EXPRESSION "all checks passed")

# The README's pictures: the script still renders every one of them, on coarse
# grids (checked only to be drawn, not against the committed full-size ones).
add_test(NAME Python.RenderPictures
  COMMAND "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering "${CMAKE_SOURCE_DIR}/scripts/render-pictures.py"
    "${CLOTH_PLUGIN_LIBRARY}" "${CMAKE_BINARY_DIR}/Testing/Temporary/pictures" --coarse)
set_tests_properties(Python.RenderPictures PROPERTIES LABELS "example"
  PASS_REGULAR_EXPRESSION "wrote .*kes-loop.png" FAIL_REGULAR_EXPRESSION "empty or missing")

# The shipped example script keeps working (documentation, not physics).
add_test(NAME Python.ExampleC0Study
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Data/examples/c0_study.py"
    "${CLOTH_PLUGIN_LIBRARY}" 9)
set_tests_properties(Python.ExampleC0Study PROPERTIES LABELS "example"
  PASS_REGULAR_EXPRESSION "250 .*500 .*1000 .*2000 .*4000 +-?[0-9.]+ +[0-9.]+ +[0-9]+")

# The cantilever scene reports a bending length close to (B / W)^(1/3): for
# k = B = 0.20394 gf cm^2/cm (2e-5 N m) and w = 0.2 kg/m^2, c = 0.02168 m; the 24-segment strip gives
# 0.0214 m (within 2 %; the regex accepts 0.0195 to 0.0239, i.e. 10 %).
add_test(NAME Apps.ClothsimCantilever
  COMMAND clothsim --scene cantilever --preset custom --k-bending 0.20394 0.20394 --threads 1)
set_tests_properties(Apps.ClothsimCantilever PROPERTIES PASS_REGULAR_EXPRESSION
  "\"bending_length_m\": 0\\.0(19[5-9]|2[0-2][0-9]|23[0-9])[0-9]*, \"expected_bending_length_m\": 0\\.0216[0-9]*, \"converged\": true")
# The default overhang follows the gravity in use: under g = 3 m/s^2 the strip is
# 2 (B/(W g))^(1/3) = 6.44 cm long and droops to the standard's ~41.5 degrees
# (43.9 at 24 segments) again; an overhang sized for 9.81 would droop far less.
add_test(NAME Apps.ClothsimCantileverOverhangFollowsGravity
  COMMAND clothsim --scene cantilever --preset custom --k-bending 0.20394 0.20394 --gravity 0 0 -3 --threads 1)
set_tests_properties(Apps.ClothsimCantileverOverhangFollowsGravity PROPERTIES PASS_REGULAR_EXPRESSION
  "\"overhang_m\": 0\\.0643[0-9]*.*\"tip_angle_deg\": 4[0-6]\\.[0-9]*.*\"expected_bending_length_m\": 0\\.0321[0-9]*")
add_test(NAME Apps.ClothsimCantileverNeedsRigidity COMMAND clothsim --scene cantilever --preset custom)
set_tests_properties(Apps.ClothsimCantileverNeedsRigidity PROPERTIES PASS_REGULAR_EXPRESSION
  "kBending \\(weft\\) must be > 0")

# A scene without contact reports contact_count as null, not a garbage integer.
add_test(NAME Apps.ClothsimKesBendingHasNoContactCount
  COMMAND clothsim --scene kes-bending-weft --preset cotton --resolution 6 5 --no-output --quiet)
set_tests_properties(Apps.ClothsimKesBendingHasNoContactCount PROPERTIES PASS_REGULAR_EXPRESSION
  "\"contact_count\": null")

# The virtual KES shear test of cotton (G = 1.5 gf/cm/deg, 2HG = 2 gf/cm): the
# reading within 5 % (1.425-1.575 and 1.9-2.1).
add_test(NAME Apps.ClothsimKesShear
  COMMAND clothsim --scene kes-shear --preset cotton --resolution 6 5 --no-output --quiet)
set_tests_properties(Apps.ClothsimKesShear PROPERTIES PASS_REGULAR_EXPRESSION
  "\"G_gf_per_cm_deg\": 1\\.(4[3-9]|5[0-7])[0-9]*, \"2HG_gf_per_cm\": (1\\.9|2\\.0|2,|2\\.10*,)")

# Fitting a KES loop: the shipped synthetic cotton loop gives the paper's lines back.
add_test(NAME Apps.ClothsimFitLoop
  COMMAND clothsim --fit-loop "${CMAKE_SOURCE_DIR}/Data/materials/cotton-bending-loop.csv")
set_tests_properties(Apps.ClothsimFitLoop PROPERTIES PASS_REGULAR_EXPRESSION
  "\"kind\": \"bending\".*\"B_gf_cm2_per_cm\": 0\\.2(000|[0-9]*e-)?[0-9]*, .*\"2HB_gf_cm_per_cm\": 0\\.(2|19999)[0-9]*")

# The specimen diameter reaches the scene: a 36 cm specimen, 40 ms after release,
# still shades about its flat 1018 cm^2 (a 30 cm one: 707 cm^2).
add_test(NAME Apps.ClothsimCusickSpecimenDiameter
  COMMAND clothsim --scene cusick --resolution 21 21 --specimen-diameter 0.36 --duration 0.04
    --no-output --quiet --threads 1)
set_tests_properties(Apps.ClothsimCusickSpecimenDiameter PROPERTIES
  PASS_REGULAR_EXPRESSION "projected area (9[6-9][0-9]|10[01][0-9])(\\.[0-9]*)? cm\\^2")

# --settle reads the Cusick drape once it has stopped moving, and says when.
add_test(NAME Apps.ClothsimCusickSettle
  COMMAND clothsim --scene cusick --resolution 21 21 --preset wool --settle --threads 1)
set_tests_properties(Apps.ClothsimCusickSettle PROPERTIES PASS_REGULAR_EXPRESSION
  "settled at t = [0-9.]+ s.*\"settled\": true, \"settled_s\": [0-9.]+, .*\"drape_coefficient\": 0\\.[0-9]+, \"drape_nodes\": [1-9][0-9]*, .*\"rms_speed_m_per_s\": [0-9.e-]+")
add_test(NAME Apps.ClothsimSettleNeedsCusick COMMAND clothsim --settle)
set_tests_properties(Apps.ClothsimSettleNeedsCusick PROPERTIES PASS_REGULAR_EXPRESSION
  "--settle reads the Cusick drape: use it with --scene cusick")

# The Cusick drape test headless: it prints the drape coefficient and nodes.
add_test(NAME Apps.ClothsimCusick
  COMMAND clothsim --scene cusick --resolution 21 21 --preset wool --integrator semi-implicit-euler
    --max-dt 0.01 --duration 1 --output-interval 0.5 --no-output --quiet)
set_tests_properties(Apps.ClothsimCusick PROPERTIES
  PASS_REGULAR_EXPRESSION "Cusick drape coefficient DC = 0\\.[0-9]+, [1-9][0-9]* nodes.*\"drape_coefficient\": 0\\.")

# The validation workflow end to end on three fabrics of a measured table.
add_test(NAME Apps.ClothsimValidate
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothsimValidate.py" $<TARGET_FILE:clothsim>
    "${CMAKE_SOURCE_DIR}/Testing/Data/validation/three-fabrics.csv"
    "${CMAKE_SOURCE_DIR}/scripts/plot-validation.py")

# The validation's convergence study (scripts/converge-validation.py).
add_test(NAME Apps.ConvergeValidation
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestConvergeValidation.py" $<TARGET_FILE:clothsim>
    "${CMAKE_SOURCE_DIR}/Testing/Data/validation/three-fabrics.csv"
    "${CMAKE_SOURCE_DIR}/scripts/converge-validation.py")

# Every scene x every integrator x {custom, cotton} through clothsim at its
# defaults (9 x 9, 0.2 s): each runs, or is refused up front with a reason
# (issue 28; Plugin.ClothDefaultsMatrix does the same through the source).
add_test(NAME Apps.ClothsimDefaultsMatrix
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothsimDefaultsMatrix.py" $<TARGET_FILE:clothsim>)
set_tests_properties(Apps.ClothsimDefaultsMatrix PROPERTIES LABELS "matrix" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "all checks passed")

# Runs that cannot go on end at once with one clear message (issue 16).
add_test(NAME Apps.ClothsimBadRunsFailFast
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestClothsimBadRuns.py" $<TARGET_FILE:clothsim>)

# clothsim's checkpoints: resumed runs are bit-identical, kills leave a whole one.
add_test(NAME Apps.ClothsimCheckpoint
  COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestClothsimCheckpoint.py"
    $<TARGET_FILE:clothsim>)

# The pvpython drape validation example reads what clothsim --validate reads.
add_test(NAME Python.ExampleDrapeValidation
  COMMAND "${SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestExampleDrapeValidation.py" "${PVPYTHON_EXECUTABLE}"
    "${CMAKE_SOURCE_DIR}/Data/examples/drape_validation.py" "${CLOTH_PLUGIN_LIBRARY}" $<TARGET_FILE:clothsim>
    "${CMAKE_SOURCE_DIR}/Testing/Data/validation/three-fabrics.csv")
set_tests_properties(Python.ExampleDrapeValidation PROPERTIES LABELS "example")
