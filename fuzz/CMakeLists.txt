# Fuzz targets (libFuzzer, clang only): the parsers that read files a person hands the program.
# Configure a separate build with clang and -DTEACHSHOW_FUZZ=ON (scripts/fuzz.sh does it): the top-level
# CMakeLists.txt then instruments every library for coverage, so the fuzzers see the parsers' branches.
foreach(target house script behaviour)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_house PRIVATE teachshow::core_base)
target_link_libraries(fuzz_script PRIVATE teachshow::core_base)
target_link_libraries(fuzz_behaviour PRIVATE teachshow::core)
# Database files (issue 11): foreign, damaged and random files are refused and left untouched.
add_executable(fuzz_database fuzz_database.cpp)
target_link_libraries(fuzz_database PRIVATE teachshow::core_base)
target_compile_options(fuzz_database PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_database PRIVATE -fsanitize=fuzzer,address,undefined)
