# SPDX-License-Identifier: GPL-3.0-or-later
# The flight computer: standard C++ only. No Qt, Bullet or GLM here.
add_library(ofs_vm STATIC
  isa.cpp
  memory_map.cpp
  machine.cpp
  interpreter.cpp
  fault_report.cpp
  program.cpp
  source_lines.cpp
  assembler.cpp
  assembler_lexer.cpp
  diagnostic_log.cpp
  listing.cpp
  assembler_text.cpp
  disassembler.cpp
  include_files.cpp
)
target_include_directories(ofs_vm PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ofs_vm PUBLIC cxx_std_20)
# The source tree's programs/lib, where a build run from where it was built finds the library.
set_source_files_properties(include_files.cpp PROPERTIES COMPILE_DEFINITIONS
                            OFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Computed goto wants one indirect jump per handler, each predicted on its own: GCC's global
# common-subexpression pass and its cross-jumping would merge them into a shared dispatch
# (GCC's manual, -fno-gcse). Measured on bench/fib.asm: 4.9 ms with both, 3.7 ms without.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(interpreter.cpp PROPERTIES COMPILE_OPTIONS "-fno-gcse;-fno-crossjumping")
endif()
