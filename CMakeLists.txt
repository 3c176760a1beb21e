cmake_minimum_required(VERSION 3.25)
project(phugoid VERSION 0.1.0 DESCRIPTION "Quantitative study of an airplane's phugoid motion" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHUGOID_WERROR "Treat compiler warnings as errors" OFF)
option(PHUGOID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHUGOID_TSAN "Build with ThreadSanitizer; the tests are then only the sweep's multi-threaded ones" OFF)
option(PHUGOID_BUILD_TESTS "Build the tests" ON)
option(PHUGOID_FUZZ "Build the libFuzzer target tests/fuzz (clang only)" OFF)
option(PHUGOID_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
# Precompiled headers (Eigen, GoogleTest, nlohmann-json, ...): each parsed once per target rather than
# once per file. Off by default under a compiler launcher such as ccache, which cannot cache a
# compilation that reads a precompiled header.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  option(PHUGOID_PCH "Precompile the headers the sources share" OFF)
else()
  option(PHUGOID_PCH "Precompile the headers the sources share" ON)
endif()

# All dependencies come from Debian packages (scripts/install-deps.sh); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
# Boost.Odeint (header-only) integrates the nonlinear equations of phugoid response/step.
find_package(Boost 1.74 REQUIRED)

add_library(phugoid_warnings INTERFACE)
target_compile_options(phugoid_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wold-style-cast
  -Wdouble-promotion -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wimplicit-fallthrough -Wformat=2
  # Unless the target sets PHUGOID_NO_NULL_DEREFERENCE_WARNING (its property, read per target).
  $<$<NOT:$<BOOL:$<TARGET_PROPERTY:PHUGOID_NO_NULL_DEREFERENCE_WARNING>>>:-Wnull-dereference>
  # GCC's alone (clang, which the fuzz build uses, has neither).
  $<$<CXX_COMPILER_ID:GNU>:-Wduplicated-cond -Wlogical-op>
  $<$<BOOL:${PHUGOID_WERROR}>:-Werror>)

add_library(phugoid_options INTERFACE)
if(PHUGOID_SANITIZE)
  target_compile_options(phugoid_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=all)
  target_link_options(phugoid_options INTERFACE -fsanitize=address,undefined)
endif()
if(PHUGOID_TSAN)
  if(PHUGOID_SANITIZE OR PHUGOID_FUZZ)
    message(FATAL_ERROR "PHUGOID_TSAN cannot be combined with PHUGOID_SANITIZE or PHUGOID_FUZZ")
  endif()
  target_compile_options(phugoid_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(phugoid_options INTERFACE -fsanitize=thread)
endif()
if(PHUGOID_FUZZ)
  target_compile_options(phugoid_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(phugoid_options INTERFACE -fsanitize=address,undefined)
endif()

# Pure computation: Eigen (and the header-only Boost.Odeint), no I/O.
add_library(phugoid_core STATIC
  src/core/atmosphere.cpp
  src/core/engine.cpp
  src/core/trim.cpp
  src/core/trim_limits.cpp
  src/core/linear_model.cpp
  src/core/linear_system.cpp
  src/core/modes.cpp
  src/core/approximations.cpp
  src/core/response.cpp
  src/core/analysis.cpp
  src/core/time_grid.cpp
  src/core/history.cpp
  src/core/integrator.cpp
  src/core/simulate.cpp
  src/core/step.cpp
  src/core/settling.cpp
  src/core/retrim.cpp
  src/core/sweep.cpp
  src/core/sweep_runner.cpp
  src/core/full_model.cpp
  src/core/full_nonlinear.cpp
  src/core/full_modes.cpp
  src/core/reduced_phugoid.cpp
  src/core/dimensional.cpp
  src/core/flying_qualities.cpp
  src/core/flying_qualities_model.cpp
  src/core/full_analysis.cpp
  src/core/etkin.cpp
  src/core/transfer_function.cpp
  src/core/full_simulate.cpp
  src/core/full_history.cpp
  src/core/four_state_history.cpp
  src/core/four_state_step.cpp
  src/core/full_step.cpp
  src/core/full_retrim.cpp)
target_include_directories(phugoid_core PUBLIC src)
target_link_libraries(phugoid_core PUBLIC Eigen3::Eigen phugoid_options PRIVATE Boost::headers phugoid_warnings)
# The core never reads errno after a math function, so std::sqrt compiles to the instruction alone
# (without the call kept for a negative argument, to set errno). No result changes: not one of
# -ffast-math's value-changing flags. About 1 % of a sweep's time (measured).
target_compile_options(phugoid_core PRIVATE -fno-math-errno)

# The exact number formatter of a sweep's output (src/io/fast_number/README.md): plain C++20, no
# dependency on the rest of phugoid.
add_library(phugoid_fast_number STATIC src/io/fast_number/fast_number.cpp)
target_include_directories(phugoid_fast_number PUBLIC src)
target_link_libraries(phugoid_fast_number PUBLIC phugoid_options PRIVATE phugoid_warnings)

# Input (YAML, units) and rendering (table, CSV, JSON).
add_library(phugoid_io STATIC
  src/io/input_error.cpp
  src/io/input_warning.cpp
  src/io/units.cpp
  src/io/yaml_tree.cpp
  src/io/case_schema.cpp
  src/io/case_merge.cpp
  src/io/case_key.cpp
  src/io/case_loader.cpp
  src/io/number_format.cpp
  src/io/outcome_text.cpp
  src/io/i18n.cpp
  src/io/render_analysis.cpp
  src/io/render_report.cpp
  src/io/render_flying_qualities.cpp
  src/io/render_full_report.cpp
  src/io/render_damp.cpp
  src/io/render_atmosphere.cpp
  src/io/render_response.cpp
  src/io/render_step.cpp
  src/io/sweep_spec.cpp
  src/io/trim_warnings.cpp
  src/io/columns.cpp
  src/io/sweep_output.cpp
  src/io/import/import_text.cpp src/io/import/avl_st.cpp src/io/import/avl_run_mass.cpp
  src/io/import/vspaero_stab.cpp src/io/import/datcom_out.cpp src/io/import/import_case.cpp
  src/io/import/import_avl_case.cpp src/io/import/import_vspaero_case.cpp src/io/import/import_datcom_case.cpp
  src/io/import/case_writer.cpp)
target_sources(phugoid_io PRIVATE src/io/atomic_file.cpp src/io/sweep_sink.cpp)
target_include_directories(phugoid_io PUBLIC src)
target_link_libraries(phugoid_io PUBLIC phugoid_core phugoid_fast_number fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp phugoid_warnings)

# The Portuguese catalog (GNU gettext, Debian's gettext package): src/i18n/pt_BR.po compiled by msgfmt
# into the build tree, where the tests find it, and installed under share/locale (io/i18n.cpp).
include(GNUInstallDirs)
find_program(MSGFMT msgfmt REQUIRED)
set(PHUGOID_CATALOG ${PROJECT_BINARY_DIR}/locale/pt_BR/LC_MESSAGES/phugoid.mo)
add_custom_command(OUTPUT ${PHUGOID_CATALOG}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/locale/pt_BR/LC_MESSAGES
                   COMMAND ${MSGFMT} --check --output-file=${PHUGOID_CATALOG} ${PROJECT_SOURCE_DIR}/src/i18n/pt_BR.po
                   DEPENDS ${PROJECT_SOURCE_DIR}/src/i18n/pt_BR.po
                   COMMENT "Compiling the Portuguese catalog phugoid.mo")
add_custom_target(phugoid_catalog ALL DEPENDS ${PHUGOID_CATALOG})
add_dependencies(phugoid_io phugoid_catalog)
target_compile_definitions(phugoid_io PRIVATE PHUGOID_BUILD_LOCALEDIR="${PROJECT_BINARY_DIR}/locale"
                                              PHUGOID_INSTALL_LOCALEDIR="${CMAKE_INSTALL_LOCALEDIR}")

# Flight tests (phugoid identify, simulate-flight-test): the estimator and the synthetic records
# (core), the flight_test: section, the recording and the outputs (io). A library of its own, so that
# what does not use it (the fuzz target) does not build it.
add_library(phugoid_flight_test STATIC
  src/core/identify.cpp
  src/core/identify_equation_error.cpp
  src/core/identify_checks.cpp
  src/core/identify_run.cpp
  src/core/synthetic_flight.cpp
  src/core/airspeed.cpp
  src/io/flight_test.cpp
  src/io/flight_recording.cpp
  src/io/flight_window.cpp
  src/io/render_identify.cpp
  src/io/render_identify_json.cpp
  src/io/render_identify_text.cpp)
target_include_directories(phugoid_flight_test PUBLIC src)
target_link_libraries(phugoid_flight_test PUBLIC phugoid_io PRIVATE phugoid_warnings)
target_compile_options(phugoid_flight_test PRIVATE -fno-math-errno)  # as the core's (no result changes)

# phugoid export: the models as state space and transfer functions for Octave/MATLAB, python-control,
# JSON and CSV. A library of its own, like the flight tests: the fuzz target does not build it.
add_library(phugoid_export STATIC
  src/io/export_model.cpp
  src/io/export_octave.cpp
  src/io/export_python.cpp
  src/io/export_json.cpp
  src/io/export_csv.cpp)
target_include_directories(phugoid_export PUBLIC src)
target_link_libraries(phugoid_export PUBLIC phugoid_io PRIVATE phugoid_warnings)

# The command layer, runnable in-process (tests call it without a shell).
add_library(phugoid_cli STATIC
  src/cli/app.cpp
  src/cli/output.cpp
  src/cli/option_checks.cpp
  src/cli/loaded_case.cpp
  src/cli/time_grid_options.cpp
  src/cli/cmd_analyze.cpp
  src/cli/cmd_atmosphere.cpp
  src/cli/cmd_response.cpp
  src/cli/cmd_step.cpp
  src/cli/cmd_columns.cpp
  src/cli/cmd_sweep.cpp
  src/cli/cmd_keys.cpp
  src/cli/cmd_units.cpp
  src/cli/cmd_init.cpp
  src/cli/cmd_export.cpp
  src/cli/cmd_identify.cpp
  src/cli/cmd_simulate_flight_test.cpp
  src/cli/cmd_import.cpp)
target_include_directories(phugoid_cli PUBLIC src)
# scripts/plot-identify.gp compiled into the binary for `phugoid identify --plot` (the same script ships
# for a saved --table fit CSV): a header generated at configure time, regenerated when the script changes.
file(READ ${PROJECT_SOURCE_DIR}/scripts/plot-identify.gp PHUGOID_PLOT_IDENTIFY_GP)
configure_file(src/cli/plot_identify_script.hpp.in ${PROJECT_BINARY_DIR}/generated/cli/plot_identify_script.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/plot-identify.gp)
target_include_directories(phugoid_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(phugoid_cli PUBLIC phugoid_io phugoid_flight_test phugoid_export CLI11::CLI11 PRIVATE phugoid_warnings)
# One translation unit (a unity build): CLI11 2.1 is header-only, and its inline code was compiled
# again in each of these files (125 s of CPU at -O3 for the fourteen, against 22 s as one file).
set_target_properties(phugoid_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# GCC's -Wnull-dereference flags CLI11's own code (the std::function of a CLI::Validator moved in
# CLI::Option::transform, inlined at -O3), not this layer's: off here, on for every other target.
set_target_properties(phugoid_cli PROPERTIES PHUGOID_NO_NULL_DEREFERENCE_WARNING ON)
target_compile_definitions(phugoid_cli PRIVATE PHUGOID_VERSION="${PROJECT_VERSION}"
                                               PHUGOID_YAML_CPP_VERSION="${yaml-cpp_VERSION}")

add_executable(phugoid src/cli/main.cpp)
target_link_libraries(phugoid PRIVATE phugoid_cli phugoid_warnings)

if(PHUGOID_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PHUGOID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Google Benchmark programs (libbenchmark-dev): measurements, not tests.
if(PHUGOID_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sweep tests/benchmarks/bench_sweep.cpp)
  target_link_libraries(bench_sweep PRIVATE phugoid_cli benchmark::benchmark phugoid_warnings)
  target_compile_definitions(bench_sweep PRIVATE PHUGOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_full_model tests/benchmarks/bench_full_model.cpp)
  target_link_libraries(bench_full_model PRIVATE phugoid_core benchmark::benchmark phugoid_warnings)
  add_executable(bench_identify tests/benchmarks/bench_identify.cpp)
  target_link_libraries(bench_identify PRIVATE phugoid_flight_test benchmark::benchmark phugoid_warnings)
  target_include_directories(bench_identify PRIVATE tests)  # identify_support.hpp: the tests' lab airplane
endif()

# The man page phugoid(1), made from the binary's own --help texts (scripts/make-manpage.sh).
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/phugoid.1
                   COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-manpage.sh $<TARGET_FILE:phugoid> ${PROJECT_VERSION}
                           > ${PROJECT_BINARY_DIR}/phugoid.1
                   DEPENDS phugoid ${PROJECT_SOURCE_DIR}/scripts/make-manpage.sh
                   COMMENT "Generating the man page phugoid(1)")
add_custom_target(phugoid_manpage ALL DEPENDS ${PROJECT_BINARY_DIR}/phugoid.1)

# `cmake --install build --prefix P`: the binary, its man page, its Portuguese catalog, bash and zsh
# completion, and under share/phugoid the example cases and the gnuplot scripts.
install(TARGETS phugoid RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PHUGOID_CATALOG} DESTINATION ${CMAKE_INSTALL_LOCALEDIR}/pt_BR/LC_MESSAGES)
install(FILES ${PROJECT_BINARY_DIR}/phugoid.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES scripts/completion/phugoid.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME phugoid)
install(FILES scripts/completion/_phugoid DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/phugoid/configs FILES_MATCHING PATTERN "*.yaml"
        PATTERN "*.csv")
install(FILES scripts/plots.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/phugoid/scripts
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/phugoid/scripts FILES_MATCHING PATTERN "*.gp")
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} OPTIONAL FILES_MATCHING PATTERN "*.md")

# `cpack -G DEB` in the build directory makes a Debian package of the same files.
set(CPACK_PACKAGE_NAME phugoid)
set(CPACK_PACKAGE_CONTACT "phugoid developers")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
