cmake_minimum_required(VERSION 3.25)
project(fetchworld VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FETCHWORLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FETCHWORLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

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
target_compile_options(fetchworld_warnings INTERFACE -Wall -Wextra -Werror -Wno-restrict)

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(simserver)
add_subdirectory(agent)
add_subdirectory(teacher)

enable_testing()
add_subdirectory(tests)
