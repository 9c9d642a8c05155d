# Fuzz targets (libFuzzer, clang only): the parsers that read files a person hands the program.
# Configure a separate build with clang and -DTEACHSHOW_FUZZ=ON; scripts/fuzz.sh does it.
foreach(target house script)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE teachshow::core_base)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
