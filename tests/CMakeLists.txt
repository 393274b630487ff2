# Where the tests find the executables and data of this build.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/TestPaths.h CONTENT
"#pragma once
#define FETCHWORLD_SIMSERVER_EXE \"$<TARGET_FILE:simserver>\"
#define FETCHWORLD_AGENTD_EXE \"$<TARGET_FILE:agentd>\"
#define FETCHWORLD_BASELINE_EXE \"$<TARGET_FILE:baseline-agent>\"
#define FETCHWORLD_TEACHER_EXE \"$<TARGET_FILE:teacher-bot>\"
#define FETCHWORLD_PLN_QUERY_EXE \"$<TARGET_FILE:pln-query>\"
#define FETCHWORLD_BUILD_DIR \"${PROJECT_BINARY_DIR}\"
#define FETCHWORLD_SOURCE_DIR \"${PROJECT_SOURCE_DIR}\"
#define FETCHWORLD_WORLDS_DIR \"${PROJECT_SOURCE_DIR}/simserver/worlds\"
#define FETCHWORLD_TEST_DATA_DIR \"${PROJECT_SOURCE_DIR}/tests/data\"
#define FETCHWORLD_AGENT_DATA_DIR \"${PROJECT_SOURCE_DIR}/agent/data\"
#define FETCHWORLD_CURRICULA_DIR \"${PROJECT_SOURCE_DIR}/teacher/curricula\"
#define FETCHWORLD_PYTHON_DIR \"${FETCHWORLD_PYTHON_DIR}\"
")

# Helpers shared by the integration tests and the benchmarks.
find_package(ZLIB REQUIRED)
add_library(fetchworld_testsupport STATIC support/ServerProcess.cpp support/ChildProcess.cpp
            support/FrameProxy.cpp
            support/HeadlessBrowser.cpp support/PngImage.cpp)
target_include_directories(fetchworld_testsupport PUBLIC ${CMAKE_CURRENT_BINARY_DIR} support)
target_link_libraries(fetchworld_testsupport PUBLIC fetchworld_simserver nlohmann_json::nlohmann_json
                      PRIVATE ZLIB::ZLIB fetchworld_warnings)
add_dependencies(fetchworld_testsupport simserver agentd baseline-agent pln-query fetchworld_python)

add_executable(fetchworld_tests
  main.cpp
  FrameTest.cpp
  CommandsTest.cpp
  FootprintTest.cpp
  ConfigReaderTest.cpp
  WorldSpecTest.cpp
  BadInputTest.cpp
  DataDefaultsTest.cpp
  PhysicsTest.cpp
  WorldActionsTest.cpp
  PerceptBuilderTest.cpp
  ServerIntegrationTest.cpp
  ServerLimitsTest.cpp
  PerceptConflationTest.cpp
  TruthFormulasTest.cpp
  AtomSpaceTest.cpp
  BackwardChainerTest.cpp
  PlnQueryTest.cpp
  KindAbstractionTest.cpp
  ObjectSearchTest.cpp
  RecognitionTest.cpp
  EventStoreTest.cpp
  PatternMinerTest.cpp
  AgentConfigTest.cpp
  AgentPlanningTest.cpp
  TryCountsTest.cpp
  PlanVariationTest.cpp
  AnalogyTest.cpp
  CurriculumTest.cpp
  TeacherSetupTest.cpp
  RewardJudgeTest.cpp
  AgentLearningTest.cpp
  AgentProcessTest.cpp
  FetchAcceptanceTest.cpp
  ViewerTest.cpp
  RecordReplayTest.cpp
  PlotLearningTest.cpp
  BaselineTest.cpp
  SweepTest.cpp
)
target_link_libraries(fetchworld_tests PRIVATE
  fetchworld_testsupport fetchworld_teacher fetchworld_agent fetchworld_agent_baselines Catch2::Catch2 fetchworld_warnings)

include(Catch)
# A name that matches no test (CMake splits names at ";") must fail, not pass with none run.
catch_discover_tests(fetchworld_tests EXTRA_ARGS --warn NoTests)

add_executable(bench-world bench/bench_world.cpp)
target_link_libraries(bench-world PRIVATE fetchworld_testsupport fetchworld_warnings)

add_executable(bench-reasoning bench/bench_reasoning.cpp)
target_include_directories(bench-reasoning PRIVATE ${CMAKE_CURRENT_BINARY_DIR} support)
target_link_libraries(bench-reasoning PRIVATE fetchworld_agent fetchworld_warnings)

add_executable(bench-perception bench/bench_perception.cpp)
target_include_directories(bench-perception PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(bench-perception PRIVATE fetchworld_agent fetchworld_simserver fetchworld_warnings)

# The installed tree works on its own (scripted: it runs cmake --install).
add_test(NAME "install: the installed binaries play fetch on their installed data"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed-tree-test.sh ${PROJECT_BINARY_DIR})

add_executable(bench-viewer bench/bench_viewer.cpp)
target_link_libraries(bench-viewer PRIVATE fetchworld_testsupport fetchworld_warnings)

add_executable(bench-soak bench/bench_soak.cpp)
target_link_libraries(bench-soak PRIVATE fetchworld_testsupport fetchworld_teacher fetchworld_warnings)

add_executable(bench-load bench/bench_load.cpp)
target_link_libraries(bench-load PRIVATE fetchworld_testsupport fetchworld_warnings)

# The Python package (python/fetchworld), with Debian's python3, python3-protobuf and numpy.
add_test(NAME "python: the Gymnasium environment with the real server, teacher and curriculum, and pip install"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_env.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME "python: the Python client against the real server"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_client.py
                 $<TARGET_FILE:simserver> ${FETCHWORLD_PYTHON_DIR})
