add_library(fetchworld_proto STATIC fetchworld.proto)
protobuf_generate(TARGET fetchworld_proto LANGUAGE cpp
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(fetchworld_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fetchworld_proto PUBLIC protobuf::libprotobuf)
set_target_properties(fetchworld_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
