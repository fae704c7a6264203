# SPDX-License-Identifier: GPL-3.0-or-later
# The flight computer's suites: the machine, the language, the disassembler, the docs table.
ofs_add_qtest(test_assembler LAYER vm SOURCES test_assembler.cpp LIBS ofs_vm)
ofs_add_qtest(test_disassembler LAYER vm SOURCES test_disassembler.cpp LIBS ofs_vm)
ofs_add_qtest(test_isa_doc LAYER vm SOURCES test_isa_doc.cpp LIBS ofs_vm)
ofs_add_qtest(test_machine LAYER vm SOURCES test_machine.cpp LIBS ofs_vm)
ofs_add_qtest(test_include LAYER vm SOURCES test_include.cpp LIBS ofs_vm)
ofs_add_qtest(test_library LAYER vm SOURCES test_library.cpp LIBS ofs_vm)
ofs_add_qtest(test_source_lines LAYER vm SOURCES test_source_lines.cpp LIBS ofs_vm)
ofs_add_qtest(test_console LAYER vm SOURCES test_console.cpp LIBS ofs_vm)
ofs_add_qtest(test_sleep LAYER vm SOURCES test_sleep.cpp LIBS ofs_vm)
