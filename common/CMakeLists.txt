# What every part shares: the wire's framing, logging, data files and the
# command line; and, apart, the blocking client and the agent loop, which
# open sockets (the world core links none).
add_library(fetchworld_common STATIC
  Framing.cpp
  Log.cpp
  ConfigReader.cpp
  CommandLine.cpp
  PolygonClusters.cpp
  Commands.cpp
  DataPaths.cpp
  TokenFile.cpp
  Footprint.cpp
)
fetchworld_expose(fetchworld_common common)
target_compile_definitions(fetchworld_common PUBLIC
  FETCHWORLD_VERSION="${PROJECT_VERSION}" BOOST_ASIO_NO_DEPRECATED)
target_compile_definitions(fetchworld_common PRIVATE
  FETCHWORLD_DATA_FROM_BIN="${FETCHWORLD_DATA_FROM_BIN}")
target_link_libraries(fetchworld_common
  PUBLIC fetchworld_proto Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
         Boost::headers Boost::program_options
  PRIVATE fetchworld_warnings)

add_library(fetchworld_client STATIC Client.cpp AgentLoop.cpp)
target_link_libraries(fetchworld_client PUBLIC fetchworld_common PRIVATE fetchworld_warnings)
