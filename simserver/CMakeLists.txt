file(READ ${CMAKE_CURRENT_SOURCE_DIR}/worlds/fetch-room.json FETCH_ROOM_JSON)
configure_file(DefaultWorld.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/DefaultWorld.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS worlds/fetch-room.json)

add_library(fetchworld_simserver STATIC
  WorldSpec.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/DefaultWorld.cpp
  Mesh.cpp
  World.cpp
  Contacts.cpp
  AvatarControl.cpp
  Commands.cpp
  PerceptionQueries.cpp
  WireConversion.cpp
  PerceptBuilder.cpp
  Connection.cpp
  StaticFiles.cpp
  WebSocketLink.cpp
  HttpServer.cpp
  Inbox.cpp
  Handshake.cpp
  LockstepGate.cpp
  CommandRouting.cpp
  Simulation.cpp
  Recording.cpp
  Replay.cpp
  Server.cpp
)
fetchworld_expose(fetchworld_simserver simserver)
target_link_libraries(fetchworld_simserver
  PUBLIC fetchworld_common PkgConfig::ODE
  PRIVATE fetchworld_warnings)

add_executable(simserver main.cpp)
target_link_libraries(simserver PRIVATE fetchworld_simserver fetchworld_warnings)

install(TARGETS simserver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
