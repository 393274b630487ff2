# libFuzzer targets (clang only: scripts/fuzz configures build-fuzz with clang++-14).
foreach(target frames world_file curriculum agent_config atomese)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE fetchworld_agent fetchworld_simserver
                        fetchworld_teacher fetchworld_warnings)
endforeach()
