# verification: analytic and published benchmarks, convergence studies, run-time-vs-error
# benchmarks. Library used by the capsflow subcommands (inflate, bench ...) and by ctest.
capsflow_add_module(verification
  SOURCES plotting.cpp inflation/inflation.cpp rbc_stretch/stretch.cpp bending/bending.cpp bending/subdivision_bending.cpp
  HEADERS plotting.hpp
  DEPS capsflow::shell capsflow::meshes capsflow::common nlohmann_json::nlohmann_json)
target_compile_definitions(capsflow_verification PRIVATE
  CAPSFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CAPSFLOW_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}")
install(DIRECTORY plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capsflow/plots)

capsflow_add_tests(verification_inflation LABEL verification TIMEOUT 600
  SOURCES inflation/test_inflation.cpp
  DEPS capsflow::verification)

capsflow_add_tests(verification_inflation_subdivision LABEL verification TIMEOUT 600
  SOURCES inflation/test_inflation_subdivision.cpp
  DEPS capsflow::verification)

# `capsflow inflate`: contradictory law options refused (exit 2), the constants recorded in the outputs.
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS AND Python3_EXECUTABLE)
  add_test(NAME inflate_cmd_options
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/inflation/check_cmd_inflate.py
                   $<TARGET_FILE:capsflow> ${CMAKE_CURRENT_BINARY_DIR}/cmd_inflate_check)
  set_tests_properties(inflate_cmd_options PROPERTIES LABELS unit TIMEOUT 60)
endif()

capsflow_add_tests(verification_bending LABEL verification TIMEOUT 300
  SOURCES bending/test_bending.cpp
  DEPS capsflow::verification)

capsflow_add_tests(verification_bending_subdivision LABEL verification TIMEOUT 300
  SOURCES bending/test_subdivision_bending.cpp
  DEPS capsflow::verification)

# The paper's figures at CI size (verification/paper/run_all.sh --quick: 32^3, 642 nodes, short
# runs, one regime check per figure). Each ctest run starts from an empty result folder.
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS)
  add_test(NAME verification_paper_quick
           COMMAND ${CMAKE_COMMAND} -E env CF=$<TARGET_FILE:capsflow> PAPER_OUT=${CMAKE_CURRENT_BINARY_DIR}/paper-quick
                   bash -c "rm -rf \"$PAPER_OUT\" && bash ${CMAKE_CURRENT_SOURCE_DIR}/paper/run_all.sh --quick")
  set_tests_properties(verification_paper_quick PROPERTIES LABELS verification TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# Many bodies at CI size (verification/many_bodies: the channel to t = 20 on two grids, suspensions
# at four fractions to t = 2): migration towards the centreline at about Faxen's speed, viscosity
# rising with the fraction, no contact lost.
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS)
  add_test(NAME verification_many_bodies_quick
           COMMAND ${CMAKE_COMMAND} -E env CF=$<TARGET_FILE:capsflow> VERIFICATION_OUT=${CMAKE_CURRENT_BINARY_DIR}/many-bodies-quick
                   QUICK=1 CHECK=1 RERUN=1
                   bash -c "bash ${CMAKE_CURRENT_SOURCE_DIR}/many_bodies/run_channel.sh && bash ${CMAKE_CURRENT_SOURCE_DIR}/many_bodies/run_suspension.sh")
  set_tests_properties(verification_many_bodies_quick PROPERTIES LABELS verification TIMEOUT 900 RUN_SERIAL TRUE)
endif()

# The stretching test of a red cell (verification/rbc_stretch): rest state, symmetry, equilibrium,
# quadratic Newton, small-load response on the coarse disc; `capsflow stretch --json` keys.
capsflow_add_tests(verification_rbc_stretch LABEL unit TIMEOUT 300
  SOURCES rbc_stretch/test_stretch.cpp
  DEPS capsflow::verification)
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS AND Python3_EXECUTABLE)
  add_test(NAME stretch_cmd_json
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/rbc_stretch/check_cmd_stretch.py
                   $<TARGET_FILE:capsflow> ${CMAKE_CURRENT_BINARY_DIR}/cmd_stretch_check)
  set_tests_properties(stretch_cmd_json PROPERTIES LABELS unit TIMEOUT 120)
endif()

# MPI runs against serial runs (verification/mpi/same_answers.sh): the sphere, two capsules and the
# channel on 1 and 2 ranks equal to the serial whole-box run bit for bit, to the default window
# solve within 1e-10; a run stopped on 2 ranks resumes on 1 rank and serially.
if(CAPSFLOW_BUILD_TESTS AND CAPSFLOW_BUILD_APPS AND CAPSFLOW_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi_same_answers
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_answers.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi-same-answers)
  set_tests_properties(mpi_same_answers PROPERTIES LABELS "verification;mpi" TIMEOUT 600 PROCESSORS 2)
endif()
