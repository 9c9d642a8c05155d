# Fuzz targets (libFuzzer, clang only): the parsers that read files a person hands the program.
# Configure a separate build with clang and -DTEACHSHOW_FUZZ=ON; scripts/fuzz.sh does it.
foreach(target house script)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE teachshow::core_base)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
add_executable(fuzz_behaviour fuzz_behaviour.cpp)
target_link_libraries(fuzz_behaviour PRIVATE teachshow::core)
target_compile_options(fuzz_behaviour PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_behaviour PRIVATE -fsanitize=fuzzer,address,undefined)
# Database files (issue 11): foreign, damaged and random files are refused and left untouched.
add_executable(fuzz_database fuzz_database.cpp)
target_link_libraries(fuzz_database PRIVATE teachshow::core_base)
target_compile_options(fuzz_database PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_database PRIVATE -fsanitize=fuzzer,address,undefined)
