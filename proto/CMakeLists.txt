add_library(fetchworld_proto STATIC fetchworld.proto)
protobuf_generate(TARGET fetchworld_proto LANGUAGE cpp
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(fetchworld_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fetchworld_proto PUBLIC protobuf::libprotobuf)
set_target_properties(fetchworld_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The Python package's wire module (python/fetchworld imports it from the source tree),
# from the same .proto, for Debian's python3-protobuf.
set(FETCHWORLD_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/python PARENT_SCOPE)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/python/fetchworld_pb2.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/python
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --python_out=${CMAKE_CURRENT_BINARY_DIR}/python
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fetchworld.proto
  DEPENDS fetchworld.proto
  COMMENT "Generating the Python module of fetchworld.proto")
add_custom_target(fetchworld_python ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/python/fetchworld_pb2.py)
