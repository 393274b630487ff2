add_library(fetchworld_common STATIC
  Frame.cpp
  Log.cpp
  Client.cpp
  ConfigReader.cpp
  CommandLine.cpp
  PolygonClusters.cpp
  Commands.cpp
  DataPaths.cpp
  TokenFile.cpp
  Footprint.cpp
  AgentLoop.cpp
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
