# The IDE (SPEC §8): Qt Widgets, QScintilla and QCustomPlot over vm/ and engine/.
find_package(Qt6 REQUIRED COMPONENTS Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
# QScintilla ships no CMake package on Debian.
find_library(OFS_QSCINTILLA_LIBRARY NAMES qscintilla2_qt6 REQUIRED)
find_path(OFS_QSCINTILLA_INCLUDE_DIR Qsci/qsciscintilla.h
  PATHS /usr/include/x86_64-linux-gnu/qt6 /usr/include/qt6 PATH_SUFFIXES "" REQUIRED)

add_library(ofs_ide STATIC
  asm_lexer.cpp
  breakpoint_condition.cpp
  breakpoints_dock.cpp
  breakpoints_model.cpp
  code_editor.cpp
  commands_dock.cpp
  debug_session.cpp
  editor_tabs.cpp
  file_io.cpp
  icons.cpp
  flight_history.cpp
  log_model.cpp
  main_window.cpp
  manual_flight.cpp
  memory_dock.cpp
  memory_model.cpp
  placeholder_view.cpp
  plots_dock.cpp
  problems_dock.cpp
  programs_dock.cpp
  programs_model.cpp
  problems_model.cpp
  recovery_store.cpp
  registers_dock.cpp
  registers_model.cpp
  sim_controller.cpp
  sim_worker.cpp
  telemetry_block_model.cpp
  telemetry_dock.cpp
  telemetry_model.cpp
  theme.cpp
  time_travel_controls.cpp
  vm_backend.cpp
)
set_target_properties(ofs_ide PROPERTIES AUTOMOC ON)
target_include_directories(ofs_ide PUBLIC ${PROJECT_SOURCE_DIR} ${OFS_QSCINTILLA_INCLUDE_DIR})
target_compile_features(ofs_ide PUBLIC cxx_std_20)
# engine/ gives the debugger its expression language and watchpoints, with or without a flight.
target_link_libraries(ofs_ide PUBLIC ofs_vm ofs_engine Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
                                     ${OFS_QSCINTILLA_LIBRARY})
target_compile_definitions(ofs_ide PRIVATE OFS_IDE_PROGRAMS_DIR="${PROJECT_SOURCE_DIR}/programs")
# The flight needs engine/; without it the IDE debugs the flight computer alone.
if(TARGET ofs_engine)
  target_sources(ofs_ide PRIVATE flight_backend.cpp)
  target_compile_definitions(ofs_ide PUBLIC OFS_IDE_HAVE_ENGINE=1)
endif()
