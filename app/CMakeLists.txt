# Only main()s and argument parsing live here (SPEC §1).
find_package(nlohmann_json REQUIRED)

set(OFS_CLI_SOURCES ofs_cli.cpp cli_vm.cpp cli_common.cpp)
if(NOT OFS_VM_ONLY)
  list(APPEND OFS_CLI_SOURCES cli_run.cpp)
endif()
add_executable(ofs-cli ${OFS_CLI_SOURCES})
target_link_libraries(ofs-cli PRIVATE ofs_vm nlohmann_json::nlohmann_json)
if(NOT OFS_VM_ONLY)
  target_link_libraries(ofs-cli PRIVATE ofs_engine)
  target_compile_definitions(ofs-cli PRIVATE OFS_HAVE_ENGINE=1)
endif()
install(TARGETS ofs-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
