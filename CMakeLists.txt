cmake_minimum_required(VERSION 3.25)
project(fetchworld VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FETCHWORLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FETCHWORLD_SANITIZE)
  # float-cast-overflow is not part of GCC's -fsanitize=undefined: a double too large for an
  # integer (a count of 1e30 in a data file) must stop the run too.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

option(FETCHWORLD_TSAN "Build with ThreadSanitizer (the server's two threads, the tests' clients)" OFF)
if(FETCHWORLD_TSAN)
  # Boost.Asio uses atomic_thread_fence, which TSan does not model (GCC -Wtsan says so).
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-tsan)
  add_link_options(-fsanitize=thread)
endif()

option(FETCHWORLD_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(FETCHWORLD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
                      -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

include(GNUInstallDirs)
find_package(Protobuf REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# Warnings as errors on our own code only; generated protobuf code gets none.
add_library(fetchworld_warnings INTERFACE)
# -Wrestrict is off: GCC 12 at -O3 reports false overlaps inside std::string's
# operator+ (GCC bug 105651), which -Werror would turn into build failures.
target_compile_options(fetchworld_warnings INTERFACE -Wall -Wextra -Werror
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Each library exposes only its own folder: its headers are reachable as
# "DIR/Header.h" from it and from what links it, so that an include that
# climbs up the layers (atoms -> pln, events -> perception, mining -> control)
# is a build error, not a convention. The build tree holds a link per library.
function(fetchworld_expose target dir)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  get_filename_component(parent ${root}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${root}/${dir} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
endfunction()

# Installed, the data files are in DATADIR/fetchworld and the executables in
# BINDIR; the executables find the data relative to themselves
# (common/DataPaths.h). The build tree mirrors that: every executable is one
# folder below the build root, and links there lead to the source's data.
file(RELATIVE_PATH FETCHWORLD_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/fetchworld)
get_filename_component(FETCHWORLD_BUILD_DATA_DIR
                       ${PROJECT_BINARY_DIR}/agent/${FETCHWORLD_DATA_FROM_BIN} ABSOLUTE)
file(MAKE_DIRECTORY ${FETCHWORLD_BUILD_DATA_DIR})
foreach(pair "agent;agent/data" "curricula;teacher/curricula" "worlds;simserver/worlds"
        "viewer;simserver/viewer")
  list(GET pair 0 name)
  list(GET pair 1 source)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${source} ${FETCHWORLD_BUILD_DATA_DIR}/${name} SYMBOLIC)
  install(DIRECTORY ${source}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fetchworld/${name})
endforeach()

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(simserver)
add_subdirectory(agent)
add_subdirectory(teacher)

if(FETCHWORLD_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
endif()
