# The IDE (SPEC §8): Qt Widgets, QScintilla and QCustomPlot over vm/ and engine/.
find_package(Qt6 REQUIRED COMPONENTS Widgets PrintSupport OpenGL OpenGLWidgets)
find_package(assimp REQUIRED)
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
  view3d/camera.cpp
  view3d/flight_gl_widget.cpp
  view3d/flight_scene.cpp
  view3d/flight_view.cpp
  view3d/gl_buffers.cpp
  view3d/mesh_data.cpp
  view3d/resources.cpp
  view3d/scene_renderer.cpp
  view3d/smoke.cpp
  view3d/star_catalog.cpp
)
set_target_properties(ofs_ide PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(ofs_ide PUBLIC ${PROJECT_SOURCE_DIR} ${OFS_QSCINTILLA_INCLUDE_DIR})
target_compile_features(ofs_ide PUBLIC cxx_std_20)
# engine/ gives the debugger its expression language and watchpoints, with or without a flight.
target_link_libraries(ofs_ide PUBLIC ofs_vm ofs_engine Qt6::Widgets Qt6::PrintSupport Qt6::OpenGL
                                     Qt6::OpenGLWidgets QCustomPlotQt6::QCustomPlotQt6
                                     ${OFS_QSCINTILLA_LIBRARY} assimp::assimp)
# The 3D view's shaders, textures, models and stars are compiled in (SPEC §9;
# resources/CREDITS.md); view3d/resources.cpp registers them.
target_sources(ofs_ide PRIVATE ${PROJECT_SOURCE_DIR}/resources/view3d.qrc)
target_compile_definitions(ofs_ide PRIVATE OFS_IDE_PROGRAMS_DIR="${PROJECT_SOURCE_DIR}/programs")
target_sources(ofs_ide PRIVATE flight_backend.cpp flight_view_source.cpp)
