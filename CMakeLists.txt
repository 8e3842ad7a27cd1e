cmake_minimum_required(VERSION 3.20)
project(capsflow VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Thin-shell capsules in flow: shell FE library + implicit immersed boundary solver")

# ---- options ---------------------------------------------------------------
option(CAPSFLOW_BUILD_TESTS    "Build the doctest suites and register them with ctest" ON)
option(CAPSFLOW_BUILD_APPS     "Build the capsflow program"                          ON)
option(CAPSFLOW_OPENMP         "Use OpenMP where available"                          ON)
option(CAPSFLOW_SANITIZE       "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CAPSFLOW_WITH_GMSH      "gmsh C++ API for .geo/.msh input"                    ON)
option(CAPSFLOW_NATIVE         "Tune for this machine (-march=native)"                OFF)
option(CAPSFLOW_PYTHON        "Build the Python module (import capsflow; pybind11)"  ON)
set(CAPSFLOW_MPI AUTO CACHE STRING "Distributed runs with MPI and FFTW-MPI (AUTO: if installed, ON, OFF)")
option(CAPSFLOW_FUZZ           "Build the fuzzing harnesses with libFuzzer (clang, fuzz/)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CapsflowDeps)      # Eigen, SuiteSparse, FFTW, gmsh, OpenMP, CLI11, toml++, json, doctest
include(CapsflowTargets)   # capsflow_add_module(), capsflow_add_tests(), warning flags

if(CAPSFLOW_BUILD_TESTS)
  enable_testing()
  capsflow_check_test_names()
endif()

if(CAPSFLOW_FUZZ)  # coverage instrumentation of everything the harnesses reach (docs/developer/fuzzing.md)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- modules (dependencies one way: meshes <- shell <- coupling -> fluid) ----
add_subdirectory(common)
add_subdirectory(meshes)
add_subdirectory(shell)
add_subdirectory(fluid)
add_subdirectory(coupling)
add_subdirectory(bim)
if(CAPSFLOW_BUILD_APPS)
  add_subdirectory(verification)
  add_subdirectory(apps)
endif()
if(CAPSFLOW_PYTHON)
  add_subdirectory(python)  # import capsflow (pybind11)
endif()
add_subdirectory(fuzz)
if(CAPSFLOW_BUILD_TESTS)
  add_subdirectory(examples/developer)  # the developer's guide's worked examples, as tests
endif()

# ---- install + package config ------------------------------------------------
include(CMakePackageConfigHelpers)
install(EXPORT capsflowTargets NAMESPACE capsflow:: FILE capsflowTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capsflow)
configure_package_config_file(cmake/capsflowConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/capsflowConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capsflow)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/capsflowConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/capsflowConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/capsflowConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capsflow)

# ---- the installed package works for projects that link the shell library alone --------------
# install_package installs the build into a scratch prefix and checks it; each example of
# examples/shell_*/ is then configured, built and run against it with find_package(capsflow).
if(CAPSFLOW_BUILD_TESTS)
  set(install_test_dir ${PROJECT_BINARY_DIR}/install-test)
  add_test(NAME install_package
           COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/test_install.sh install ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${install_test_dir})
  set_tests_properties(install_package PROPERTIES LABELS unit TIMEOUT 120 FIXTURES_SETUP capsflow_installed)
  foreach(example consumer volume_control point_load)
    add_test(NAME install_${example}
             COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/test_install.sh example ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR} ${install_test_dir} shell_${example})
    set_tests_properties(install_${example} PROPERTIES LABELS unit TIMEOUT 180 FIXTURES_REQUIRED capsflow_installed)
  endforeach()
endif()
