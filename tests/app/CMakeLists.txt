# ofs-cli tested as a user runs it: the real binary through QProcess.
ofs_add_qtest(test_cli SOURCES test_cli.cpp)
target_compile_definitions(test_cli PRIVATE OFS_CLI_PATH="$<TARGET_FILE:ofs-cli>")
add_dependencies(test_cli ofs-cli)
