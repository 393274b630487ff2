add_library(fetchworld_common STATIC
  Frame.cpp
  Log.cpp
  Client.cpp
  ConfigReader.cpp
  CommandLine.cpp
  PolygonClusters.cpp
  Commands.cpp
)
target_include_directories(fetchworld_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fetchworld_common PUBLIC
  FETCHWORLD_VERSION="${PROJECT_VERSION}" BOOST_ASIO_NO_DEPRECATED)
target_link_libraries(fetchworld_common
  PUBLIC fetchworld_proto Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
         Boost::headers Boost::program_options
  PRIVATE fetchworld_warnings)
