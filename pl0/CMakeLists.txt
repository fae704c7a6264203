# SPDX-License-Identifier: GPL-3.0-or-later
# Flight PL/0: the compiler from the higher-level language to the flight computer's assembly.
# Standard C++ only, on top of vm/ (the assembler turns its output into byte-code).
add_library(ofs_pl0 STATIC
  diagnostics.cpp
  lexer.cpp
  parser.cpp
  builtins.cpp
  checker.cpp
  codegen.cpp
  runtime.cpp
  compiler.cpp
  debug_info.cpp
)
target_link_libraries(ofs_pl0 PUBLIC ofs_vm)
target_compile_features(ofs_pl0 PUBLIC cxx_std_20)
