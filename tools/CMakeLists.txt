# The simulator core is a library (roost_sim) so that roost-train and the tests drive it in-process;
# roost-server is a thin TCP front (roost_server) over it.
file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/src/*.cpp)
if(sim_sources)
  add_library(roost_sim STATIC ${sim_sources})
  target_include_directories(roost_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
  target_link_libraries(roost_sim PUBLIC roost_protocol roost_robot PkgConfig::ODE Eigen3::Eigen
                                  PRIVATE roost_options)
endif()

file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/src/*.cpp)
if(server_sources AND TARGET roost_sim)
  add_library(roost_server STATIC ${server_sources})
  target_include_directories(roost_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/server/include)
  target_link_libraries(roost_server PUBLIC roost_sim roost_net spdlog::spdlog fmt::fmt PRIVATE roost_options)
  add_executable(roost-server ${CMAKE_CURRENT_SOURCE_DIR}/server/main.cpp)
  target_link_libraries(roost-server PRIVATE roost_server CLI11::CLI11 roost_options)
endif()

file(GLOB train_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/train/src/*.cpp)
if(train_sources AND TARGET roost_sim)
  add_library(roost_train STATIC ${train_sources})
  target_include_directories(roost_train PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/train/include)
  target_link_libraries(roost_train PUBLIC roost_sim roost_motion PRIVATE roost_options)
  add_executable(roost-train ${CMAKE_CURRENT_SOURCE_DIR}/train/main.cpp)
  target_link_libraries(roost-train PRIVATE roost_train CLI11::CLI11 roost_options)
endif()

add_executable(roost-localization-report ${CMAKE_CURRENT_SOURCE_DIR}/measure/localization_report.cpp)
target_link_libraries(roost-localization-report PRIVATE nlohmann_json::nlohmann_json roost_options)
