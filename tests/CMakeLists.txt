find_package(Qt6 REQUIRED COMPONENTS Core Test)

# ofs_add_qtest(NAME SOURCES a.cpp ... LIBS lib ...): one Qt Test executable, one CTest test.
# OFS_SOURCE_DIR is defined for tests that read programs/ or resources/.
function(ofs_add_qtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Core Qt6::Test ${T_LIBS})
  target_compile_definitions(${name} PRIVATE OFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             OFS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
endfunction()

add_subdirectory(vm)
add_subdirectory(pl0)
add_subdirectory(app)
if(NOT OFS_VM_ONLY)
  add_subdirectory(engine)
  if(TARGET ofs_ide)
    add_subdirectory(ide)
  endif()
endif()
