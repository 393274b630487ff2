add_library(fetchworld_teacher STATIC
  ScriptedFetcher.cpp
  Curriculum.cpp
  TeacherBot.cpp
  ScriptedDemo.cpp
)
target_link_libraries(fetchworld_teacher PUBLIC fetchworld_common PRIVATE fetchworld_warnings)
target_compile_definitions(fetchworld_teacher PUBLIC
  FETCHWORLD_CURRICULA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/curricula")

add_executable(scripted-demo scripted_demo_main.cpp)
target_link_libraries(scripted-demo PRIVATE fetchworld_teacher fetchworld_warnings)

add_executable(teacher-bot teacher_main.cpp)
target_link_libraries(teacher-bot PRIVATE fetchworld_teacher fetchworld_warnings)
