add_library(fetchworld_teacher STATIC
  scripted/ScriptedFetcher.cpp
  Condition.cpp
  Curriculum.cpp
  RewardJudge.cpp
  TeacherBot.cpp
  scripted/ScriptedDemo.cpp
)
fetchworld_expose(fetchworld_teacher teacher)
target_link_libraries(fetchworld_teacher PUBLIC fetchworld_client PRIVATE fetchworld_warnings)

add_executable(scripted-demo scripted_demo_main.cpp)
target_link_libraries(scripted-demo PRIVATE fetchworld_teacher fetchworld_warnings)

add_executable(teacher-bot teacher_main.cpp)
target_link_libraries(teacher-bot PRIVATE fetchworld_teacher fetchworld_warnings)

install(TARGETS teacher-bot scripted-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
