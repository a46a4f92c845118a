cmake_minimum_required(VERSION 3.25)
project(roost VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROOST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROOST_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ROOST_BUILD_BENCH "Build the Google Benchmark programs in test/bench" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Warnings and sanitizers apply to our own targets only, through this interface library.
add_library(roost_options INTERFACE)
target_compile_options(roost_options INTERFACE -Wall -Wextra -Werror)
if(ROOST_SANITIZE)
  target_compile_options(roost_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(roost_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(LibXml2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(cmake/RoostModule.cmake)

# Layers as in docs/architecture.md: a module may only link modules of a lower layer.
roost_module(sexp)
roost_module(net DEPS Threads::Threads)
roost_module(xml DEPS LibXml2::LibXml2)
roost_module(robot DEPS Eigen3::Eigen)
roost_module(protocol DEPS roost_sexp roost_robot nlohmann_json::nlohmann_json)
roost_module(world DEPS roost_protocol roost_robot Eigen3::Eigen)
roost_module(motion DEPS roost_robot roost_xml Eigen3::Eigen LibXml2::LibXml2)
roost_module(behavior DEPS roost_xml LibXml2::LibXml2)
roost_module(skills DEPS roost_behavior roost_world roost_motion fmt::fmt)
roost_module(strategy DEPS roost_world roost_behavior roost_xml)
roost_module(agent DEPS roost_net roost_protocol roost_world roost_motion roost_behavior roost_skills
                        roost_strategy spdlog::spdlog fmt::fmt nlohmann_json::nlohmann_json
                        roost_xml)

if(EXISTS ${CMAKE_SOURCE_DIR}/src/agent/main/roost_agent_main.cpp)
  add_executable(roost-agent src/agent/main/roost_agent_main.cpp)
  target_link_libraries(roost-agent PRIVATE roost_agent CLI11::CLI11 roost_options)
  target_compile_definitions(roost-agent PRIVATE ROOST_DEFAULT_CONF="${CMAKE_SOURCE_DIR}/conf/agent.xml")
endif()

add_subdirectory(tools)

if(ROOST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
