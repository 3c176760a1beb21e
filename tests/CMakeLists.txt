find_package(GTest 1.10 REQUIRED)
include(GoogleTest)

# The headers every test file reads, parsed once per build (PHUGOID_PCH) rather than once per file.
set(PHUGOID_TEST_PCH <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense> <algorithm> <cmath> <complex>
    <filesystem> <fstream> <optional> <sstream> <string> <string_view> <vector>)

if(PHUGOID_TSAN)
  # ThreadSanitizer: only the sweep's multi-threaded tests, those of the runner and of the command
  # (which computes its rows on as many threads as there are cores, or on --threads N), in two
  # GoogleTest shards.
  add_executable(phugoid_tsan_tests test_sweep_runner.cpp test_sweep_cmd.cpp)
  target_include_directories(phugoid_tsan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(phugoid_tsan_tests PRIVATE phugoid_cli GTest::gtest GTest::gtest_main phugoid_warnings)
  target_compile_definitions(phugoid_tsan_tests PRIVATE PHUGOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(phugoid_tsan_tests PROPERTIES PHUGOID_NO_NULL_DEREFERENCE_WARNING ON)
  foreach(shard 0 1)
    add_test(NAME unit.tsan${shard} COMMAND phugoid_tsan_tests)
    set_tests_properties(unit.tsan${shard} PROPERTIES LABELS unit
      ENVIRONMENT "GTEST_TOTAL_SHARDS=2;GTEST_SHARD_INDEX=${shard}"
      ENVIRONMENT_MODIFICATION "LANGUAGE=unset:;LC_ALL=unset:;LC_MESSAGES=unset:;LANG=set:C.UTF-8")
  endforeach()
  return()
endif()

# Unit and reference tests (GoogleTest). Oracles are the spec's values, published ISA tables,
# identities and finite differences: never the code's own constants.
add_executable(phugoid_tests
  test_atmosphere.cpp
  test_reference.cpp
  test_linear_model.cpp
  test_modes.cpp
  test_accuracy.cpp
  test_response.cpp
  test_units.cpp
  test_engine.cpp
  test_yaml_tree.cpp
  test_case_schema.cpp
  test_case_merge.cpp
  test_case_key.cpp
  test_keys_cmd.cpp
  test_case_loader.cpp
  test_render.cpp
  test_cli.cpp
  test_simulate.cpp
  test_response_cmd.cpp
  test_step.cpp
  test_linear_system.cpp
  test_etkin_history.cpp
  test_etkin_step.cpp
  test_four_state.cpp
  test_step_cmd.cpp
  test_settling.cpp
  test_retrim.cpp
  test_history.cpp
  test_time_grid.cpp
  test_fuzz_regressions.cpp
  test_sweep.cpp
  test_fast_number.cpp
  test_sweep_spec.cpp
  test_sweep_cmd.cpp
  test_sweep_runner.cpp
  test_sweep_extras.cpp
  test_atomic_file.cpp
  test_hazards.cpp
  test_readme.cpp
  test_columns.cpp
  test_full_model.cpp
  test_full_model_identities.cpp
  test_full_model_nonlinear.cpp
  test_published_configs.cpp
  test_full_response.cpp
  test_full_output.cpp
  test_dimensional.cpp
  test_flying_qualities.cpp
  test_full_parts.cpp
  test_airbus_configs.cpp
  test_layer_crossing.cpp
  test_mode_shape_phases.cpp
  test_trim_limits.cpp
  test_plausibility.cpp
  test_damp.cpp
  test_i18n.cpp
  linear_algebra.cpp
  test_polish.cpp
  test_identify.cpp
  test_identify_monte_carlo.cpp
  test_identify_io.cpp
  test_import.cpp
  test_export.cpp
  fuzz/harness.cpp)
target_include_directories(phugoid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phugoid_tests PRIVATE phugoid_cli GTest::gtest GTest::gtest_main phugoid_warnings)
target_compile_definitions(phugoid_tests PRIVATE
  PHUGOID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests' own code at -O1 in an optimized build: what they test is the libraries, which keep
# the build type's -O3, while -O3 on the test files' many assertions made their compilation take
# about 40 % longer (test_sweep.cpp: 18.2 s at -O3, 10.5 s at -O1) for no gain in the run.
target_compile_options(phugoid_tests PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
# GCC's -Wnull-dereference flags libstdc++'s own code inlined into the test files (a vector's
# insert in test_support.hpp's run(), a string built from an istreambuf_iterator): off for the
# tests, on for the libraries.
set_target_properties(phugoid_tests PROPERTIES PHUGOID_NO_NULL_DEREFERENCE_WARNING ON)
if(PHUGOID_PCH)
  target_precompile_headers(phugoid_tests PRIVATE ${PHUGOID_TEST_PCH})
endif()
# Every test runs in English whatever the caller's locale (a test that wants Portuguese asks for it).
set(PHUGOID_TEST_LOCALE "LANGUAGE=unset:;LC_ALL=unset:;LC_MESSAGES=unset:;LANG=set:C.UTF-8")
# Each test has one CTest label: `reference` for the published-value checks (the notes' reference
# values, the published airplanes, the ISA tables), `unit` for the other GoogleTest tests, `cli` for
# the tests of the binary and the scripts; `ctest -L reference` runs the first alone.
set(PHUGOID_REFERENCE_TESTS
    "Reference*.*:PublishedConfigs.*:AirbusConfigs.*:FullModelNavion.*:FullModelBoeingFc2.*:FullModelEtkin747.*:Atmosphere.MatchesPublished*")
if(PHUGOID_SANITIZE)
  # Under the sanitizers a process of phugoid_tests costs about 0.8 s to start and stop whatever
  # it runs (CI: 924 tests, one process each, took 1048 s of CPU, the shortest 0.81 s), so there
  # the tests run in a few processes of GoogleTest's own shards rather than one process each.
  set(PHUGOID_TEST_SHARDS 8)
  # The identification's Monte-Carlo (800 synthetic flights identified: 15 s of CPU in Release) is
  # a statistical check of the estimator, not of memory, and under the sanitizers' -O0 it ran for
  # more than 16 min of CPU: it runs in the optimized build alone. Its code runs here in the other
  # Identify* tests.
  set(PHUGOID_NOT_UNDER_SANITIZERS "IdentifyMonteCarlo.*")
  math(EXPR last_shard "${PHUGOID_TEST_SHARDS} - 1")
  foreach(shard RANGE ${last_shard})
    add_test(NAME unit.shard${shard} COMMAND phugoid_tests
             "--gtest_filter=-${PHUGOID_REFERENCE_TESTS}:${PHUGOID_NOT_UNDER_SANITIZERS}")
    set_tests_properties(unit.shard${shard} PROPERTIES LABELS unit
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${PHUGOID_TEST_SHARDS};GTEST_SHARD_INDEX=${shard}"
      ENVIRONMENT_MODIFICATION "${PHUGOID_TEST_LOCALE}")
  endforeach()
  add_test(NAME reference.all COMMAND phugoid_tests "--gtest_filter=${PHUGOID_REFERENCE_TESTS}")
  set_tests_properties(reference.all PROPERTIES LABELS reference ENVIRONMENT_MODIFICATION "${PHUGOID_TEST_LOCALE}")
else()
  gtest_discover_tests(phugoid_tests TEST_FILTER "-${PHUGOID_REFERENCE_TESTS}" TEST_LIST phugoid_unit_tests
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT_MODIFICATION "${PHUGOID_TEST_LOCALE}")
  gtest_discover_tests(phugoid_tests TEST_FILTER "${PHUGOID_REFERENCE_TESTS}" TEST_LIST phugoid_reference_tests
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS reference ENVIRONMENT_MODIFICATION "${PHUGOID_TEST_LOCALE}")
endif()

# The binary itself, as a user runs it: exit code and message for each shipped config and each
# file of the bad-input corpus.
set(PHUGOID_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
function(phugoid_cli_test name exit_code expected_substring)
  add_test(NAME cli.${name}
           COMMAND bash ${PHUGOID_EXPECT} $<TARGET_FILE:phugoid> ${exit_code} "${expected_substring}" ${ARGN}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()
include(cli/shipped_configs.cmake)
include(cli/sweep.cmake)
include(bad_input.cmake)
include(cli/response.cmake)
include(cli/plausibility.cmake)
include(cli/identify.cmake)
include(cli/import.cmake)
include(cli/export.cmake)
include(cli/flying_qualities.cmake)

# Standard input as a case file, through a real pipe.
add_test(NAME cli.stdin
         COMMAND bash -c "$<TARGET_FILE:phugoid> analyze - --format csv < configs/mirage-iii.yaml | grep -q ',0.0816234'"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# A closed pipe ends the run quietly: no error message.
add_test(NAME cli.closed_pipe
         COMMAND bash -c "err=$(mktemp); $<TARGET_FILE:phugoid> atmosphere --step 1 --to 84852 --format csv 2>$err | head -c 10 >/dev/null; test ! -s $err; s=$?; rm -f $err; exit $s"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Every shell example of the README runs (test_readme.cpp compares the outputs it shows).
add_test(NAME cli.readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_commands.sh $<TARGET_FILE:phugoid> ${PROJECT_SOURCE_DIR})
# `phugoid COMMAND --help` runs for every subcommand `phugoid --help` lists.
add_test(NAME cli.subcommand_help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/subcommand_help.sh $<TARGET_FILE:phugoid>)
# bash and zsh completion: a command after a global option, the values of aircraft.engine= and
# condition.atmosphere= (zsh where it is installed).
add_test(NAME cli.completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/completion.sh $<TARGET_FILE:phugoid> ${PROJECT_SOURCE_DIR})
# The man page renders without a troff warning and its FILES list every shipped case.
add_test(NAME cli.manpage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/manpage.sh ${PROJECT_BINARY_DIR}/phugoid.1 ${PROJECT_SOURCE_DIR})
# cmake --install into a scratch prefix: the installed binary, man page and completion work.
add_test(NAME cli.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/install.sh ${PROJECT_BINARY_DIR})
# The Portuguese catalog is complete and matches the sources; LANG, LANGUAGE and --lang choose the language.
add_test(NAME cli.i18n COMMAND bash tests/cli/i18n.sh $<TARGET_FILE:phugoid> WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
get_directory_property(phugoid_cli_tests TESTS)
list(FILTER phugoid_cli_tests EXCLUDE REGEX "^(unit|reference)[.]")
set_tests_properties(${phugoid_cli_tests} PROPERTIES LABELS cli ENVIRONMENT_MODIFICATION "${PHUGOID_TEST_LOCALE}")
