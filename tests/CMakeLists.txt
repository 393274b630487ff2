# Where the tests find the executables and data of this build.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/TestPaths.h CONTENT
"#pragma once
#define FETCHWORLD_SIMSERVER_EXE \"$<TARGET_FILE:simserver>\"
#define FETCHWORLD_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\"
#define FETCHWORLD_WORLDS_DIR \"${PROJECT_SOURCE_DIR}/simserver/worlds\"
#define FETCHWORLD_TEST_DATA_DIR \"${PROJECT_SOURCE_DIR}/tests/data\"
")

add_executable(fetchworld_tests
  main.cpp
  FrameTest.cpp
  ConfigReaderTest.cpp
  WorldSpecTest.cpp
  PhysicsTest.cpp
  ActionsTest.cpp
  PerceptionTest.cpp
  ServerProcess.cpp
  ServerIntegrationTest.cpp
)
target_include_directories(fetchworld_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fetchworld_tests PRIVATE
  fetchworld_simserver fetchworld_teacher Catch2::Catch2 fetchworld_warnings)
add_dependencies(fetchworld_tests simserver)

include(Catch)
catch_discover_tests(fetchworld_tests)
