# The world server in rooms, one library each, each over the ones before:
# world/ (the ODE world and what an avatar perceives; no networking), net/
# (connections, the Hello, what a serving side is handed), http/ (the page's
# HTTP and WebSocket side), replay/ (recordings and their replay); and here
# the Simulation that serves a live world, and the Server that wires them.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/worlds/fetch-room.json FETCH_ROOM_JSON)
configure_file(world/DefaultWorld.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/DefaultWorld.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS worlds/fetch-room.json)

function(fetchworld_server_room target dir)
  cmake_parse_arguments(PARSE_ARGV 2 ROOM "" "" "SOURCES;DEPENDS")
  add_library(${target} STATIC ${ROOM_SOURCES})
  fetchworld_expose(${target} ${dir})
  target_link_libraries(${target} PUBLIC ${ROOM_DEPENDS} PRIVATE fetchworld_warnings)
endfunction()

fetchworld_server_room(fetchworld_world simserver/world
  SOURCES world/WorldSpec.cpp ${CMAKE_CURRENT_BINARY_DIR}/DefaultWorld.cpp world/Mesh.cpp
          world/World.cpp world/Contacts.cpp world/AvatarControl.cpp world/WorldCommands.cpp
          world/PerceptionQueries.cpp world/WireConversion.cpp world/PerceptBuilder.cpp
  DEPENDS fetchworld_common PkgConfig::ODE)
fetchworld_server_room(fetchworld_server_net simserver/net
  SOURCES net/Connection.cpp net/Inbox.cpp net/Handshake.cpp net/PerceptConflation.cpp
          net/HelloPacing.cpp
  DEPENDS fetchworld_world fetchworld_client)
fetchworld_server_room(fetchworld_server_http simserver/http
  SOURCES http/StaticFiles.cpp http/WebSocketLink.cpp http/HttpServer.cpp
  DEPENDS fetchworld_server_net)
fetchworld_server_room(fetchworld_replay simserver/replay
  SOURCES replay/Recording.cpp replay/Replay.cpp
  DEPENDS fetchworld_server_net)
fetchworld_server_room(fetchworld_simserver simserver
  SOURCES LockstepGate.cpp CommandRouting.cpp Simulation.cpp Server.cpp
  DEPENDS fetchworld_server_http fetchworld_replay)

add_executable(simserver main.cpp)
target_link_libraries(simserver PRIVATE fetchworld_simserver fetchworld_warnings)

install(TARGETS simserver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
