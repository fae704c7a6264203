# libFuzzer targets (clang). Built by scripts/fuzz.sh in build-fuzz/ with OFS_BUILD_FUZZERS=ON.
set(OFS_FUZZ_TARGETS fuzz_assembler fuzz_interpreter fuzz_roundtrip)
foreach(target ${OFS_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ofs_vm)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
