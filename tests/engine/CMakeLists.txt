# The flight engine's suites: one per engine file they specify (test_bus.cpp <-> bus.cpp, …),
# plus the accuracy targets (docs/design.md, "Accuracy") and the shipped programs. CTest names
# start with test_engine_ so that `ctest -R engine` runs exactly these.
foreach(name
    atmosphere
    forces
    rocket
    physics_world
    bus
    condition
    watchpoints
    orbit
    scenario
    resources
    simulation
    timeline
    recording
    prediction
    headless_report
    mission
    moon
    staging
    ground_contact
    attitude
    missions
    accuracy
    programs)
  ofs_add_qtest(test_engine_${name} SOURCES test_${name}.cpp LIBS ofs_engine)
endforeach()
