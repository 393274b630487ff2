# The agent's mind, one library per layer, each depending only downward:
# atoms; pln and events over atoms; perception over events; actions (the
# body's vocabulary) over perception; mining over events and pln; control
# over all of them.
function(fetchworld_agent_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 LAYER "" "" "SOURCES;DEPENDS")
  add_library(fetchworld_agent_${name} STATIC ${LAYER_SOURCES})
  fetchworld_expose(fetchworld_agent_${name} agent/${name})
  target_link_libraries(fetchworld_agent_${name} PUBLIC ${LAYER_DEPENDS} PRIVATE fetchworld_warnings)
endfunction()

fetchworld_agent_layer(atoms
  SOURCES atoms/TruthValue.cpp atoms/AtomType.cpp atoms/AtomSpace.cpp atoms/Atomese.cpp
  DEPENDS fetchworld_common)
# A rule is a file of pln/rules/ (and its entry in pln/rules/RuleSet.cpp).
file(GLOB pln_rules CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pln/rules/*.cpp)
fetchworld_agent_layer(pln
  SOURCES pln/Formulas.cpp pln/TemporalFormulas.cpp pln/Unifier.cpp pln/ProofTree.cpp
          pln/BackwardChainer.cpp pln/Schematizer.cpp pln/TrajectoryPrinter.cpp
          pln/KindAbstraction.cpp pln/Analogy.cpp pln/ImplicationIndex.cpp
          ${pln_rules}
  DEPENDS fetchworld_agent_atoms)
fetchworld_agent_layer(events
  SOURCES events/EventStore.cpp
  DEPENDS fetchworld_agent_atoms)
fetchworld_agent_layer(perception
  SOURCES perception/Prototypes.cpp perception/ObjectRecognizer.cpp
          perception/PerceptualPredicates.cpp perception/ObjectSearch.cpp perception/Attention.cpp
          perception/ObjectRelations.cpp perception/CarriedObjects.cpp
  DEPENDS fetchworld_agent_events)
fetchworld_agent_layer(actions
  SOURCES actions/ActionVocabulary.cpp actions/ActionCommand.cpp actions/Intent.cpp actions/Body.cpp
  DEPENDS fetchworld_agent_perception)
fetchworld_agent_layer(mining
  SOURCES mining/MinerOptions.cpp mining/PatternMiner.cpp mining/PatternEvaluation.cpp
  DEPENDS fetchworld_agent_events fetchworld_agent_pln)
fetchworld_agent_layer(control
  SOURCES control/AgentConfig.cpp control/Present.cpp control/Expectations.cpp
          control/PlanVariation.cpp control/Variations.cpp control/Planner.cpp
          control/TryCounts.cpp control/Explorer.cpp control/StepExecutor.cpp
          control/AgentMind.cpp control/MindReport.cpp control/MindPublisher.cpp
          control/AgentDaemon.cpp
  DEPENDS fetchworld_agent_actions fetchworld_agent_mining fetchworld_client)

# Baseline learners for comparisons, over the same perception and actions.
fetchworld_agent_layer(baselines
  SOURCES baselines/BaselineConfig.cpp baselines/StateAbstraction.cpp baselines/QLearner.cpp
          baselines/RandomLearner.cpp baselines/BaselineAgent.cpp
  DEPENDS fetchworld_agent_actions fetchworld_client)

# The whole mind, for the executables and the tests.
add_library(fetchworld_agent INTERFACE)
target_link_libraries(fetchworld_agent INTERFACE fetchworld_agent_control)

add_executable(pln-query pln_query_main.cpp)
target_link_libraries(pln-query PRIVATE fetchworld_agent fetchworld_warnings)

add_executable(agentd agentd_main.cpp)
target_link_libraries(agentd PRIVATE fetchworld_agent fetchworld_warnings)

add_executable(baseline-agent baseline_main.cpp)
target_link_libraries(baseline-agent PRIVATE fetchworld_agent_baselines fetchworld_warnings)

install(TARGETS agentd pln-query baseline-agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
