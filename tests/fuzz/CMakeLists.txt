# The libFuzzer target over the case loader, the quantity parser and the analysis (clang only;
# scripts/fuzz.sh configures a build with -DPHUGOID_FUZZ=ON).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PHUGOID_FUZZ needs clang (CXX=clang++)")
endif()
add_executable(phugoid_fuzz fuzz_main.cpp harness.cpp)
target_link_libraries(phugoid_fuzz PRIVATE phugoid_io phugoid_warnings)
target_link_options(phugoid_fuzz PRIVATE -fsanitize=fuzzer)
