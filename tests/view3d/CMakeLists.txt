# The 3D view: its math without a GPU, and its pictures under xvfb-run (Mesa llvmpipe gives
# OpenGL 4.5 core there; the offscreen platform has no OpenGL at all).
ofs_add_qtest(test_view3d_math SOURCES test_view3d_math.cpp LIBS ofs_ide)

find_program(OFS_XVFB_RUN xvfb-run)
if(OFS_XVFB_RUN AND TARGET ofs_engine)
  add_executable(test_flight_view test_flight_view.cpp)
  target_link_libraries(test_flight_view PRIVATE ofs_ide Qt6::Test)
  target_compile_definitions(test_flight_view PRIVATE OFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(test_flight_view PROPERTIES AUTOMOC ON)
  add_test(NAME test_flight_view
           COMMAND ${OFS_XVFB_RUN} -a -s "-screen 0 1920x1080x24"
                   $<TARGET_FILE:test_flight_view> -platform xcb)
else()
  message(STATUS "xvfb-run not found: the 3D view's OpenGL tests are not registered")
endif()
