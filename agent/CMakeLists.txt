# The agent's mind, in layers that depend only downward: atoms, then pln.
add_library(fetchworld_agent STATIC
  atoms/TruthValue.cpp
  atoms/AtomType.cpp
  atoms/AtomSpace.cpp
  atoms/Atomese.cpp
  pln/Formulas.cpp
  pln/TemporalFormulas.cpp
  pln/Unifier.cpp
  pln/ProofTree.cpp
  pln/BackwardChainer.cpp
  pln/Schematizer.cpp
  pln/TrajectoryPrinter.cpp
  perception/Prototypes.cpp
  perception/ObjectRecognizer.cpp
  perception/PerceptualPredicates.cpp
  events/EventStore.cpp
  mining/MinerOptions.cpp
  mining/SchematicMiner.cpp
  control/AgentConfig.cpp
  control/AgentMind.cpp
)
target_include_directories(fetchworld_agent PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fetchworld_agent PUBLIC
  FETCHWORLD_AGENT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(fetchworld_agent PUBLIC fetchworld_common PRIVATE fetchworld_warnings)

add_executable(pln-query pln_query_main.cpp)
target_link_libraries(pln-query PRIVATE fetchworld_agent fetchworld_common fetchworld_warnings)

add_executable(agentd agentd_main.cpp)
target_link_libraries(agentd PRIVATE fetchworld_agent fetchworld_common fetchworld_warnings)
