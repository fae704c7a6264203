# The flight engine: physics, the ODDMA bus, the simulation loop, scenarios (docs/design.md).
# Uses vm/, Bullet (double precision), GLM and nlohmann_json; never Qt.
find_package(PkgConfig REQUIRED)
# Bullet's own CMake config for float64 is broken on Debian 12; pkg-config is not.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(ofs_engine STATIC
  atmosphere.cpp
  attitude_dynamics.cpp
  bus.cpp
  condition.cpp
  events.cpp
  forces.cpp
  moon.cpp
  headless_flight.cpp
  headless_report.cpp
  grading.cpp
  history.cpp
  mass_properties.cpp
  mission.cpp
  orbit.cpp
  physics_model.cpp
  physics_world.cpp
  place_text.cpp
  ground_contact.cpp
  prediction.cpp
  recording.cpp
  resources.cpp
  rocket.cpp
  scenario.cpp
  simulation.cpp
  timeline.cpp
  watchpoints.cpp
)
target_include_directories(ofs_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ofs_engine PUBLIC cxx_std_20)
target_link_libraries(ofs_engine PUBLIC ofs_vm ofs_pl0 PkgConfig::BULLET glm::glm nlohmann_json::nlohmann_json)
# The build a recording names (engine/recording.h): the project version and `git describe`,
# fixed at configure time.
find_package(Git QUIET)
set(OFS_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE OFS_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
endif()
if(OFS_GIT_DESCRIBE)
  set(OFS_BUILD_VERSION "${PROJECT_VERSION}+${OFS_GIT_DESCRIBE}")
else()
  set(OFS_BUILD_VERSION "${PROJECT_VERSION}")
endif()
set_source_files_properties(recording.cpp PROPERTIES
  COMPILE_DEFINITIONS "OFS_BUILD_VERSION=\"${OFS_BUILD_VERSION}\"")

# The last place resources.cpp looks for scenarios: the source tree (a build that is not installed).
target_compile_definitions(ofs_engine PRIVATE OFS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ofs/resources)
