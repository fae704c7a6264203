# The flight computer's suites: the machine, the language, the disassembler, the docs table.
ofs_add_qtest(test_assembler SOURCES test_assembler.cpp LIBS ofs_vm)
ofs_add_qtest(test_disassembler SOURCES test_disassembler.cpp LIBS ofs_vm)
ofs_add_qtest(test_isa_doc SOURCES test_isa_doc.cpp LIBS ofs_vm)
ofs_add_qtest(test_machine SOURCES test_machine.cpp LIBS ofs_vm)
ofs_add_qtest(test_include SOURCES test_include.cpp LIBS ofs_vm)
ofs_add_qtest(test_library SOURCES test_library.cpp LIBS ofs_vm)
