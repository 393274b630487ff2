add_library(fetchworld_teacher STATIC
  ScriptedFetcher.cpp
  ScriptedTeacher.cpp
  ScriptedDemo.cpp
)
target_link_libraries(fetchworld_teacher PUBLIC fetchworld_common PRIVATE fetchworld_warnings)

add_executable(scripted-demo scripted_demo_main.cpp)
target_link_libraries(scripted-demo PRIVATE fetchworld_teacher fetchworld_warnings)
