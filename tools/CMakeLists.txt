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
  target_link_libraries(roost_train PUBLIC roost_sim roost_motion roost_xml
                                    PRIVATE fmt::fmt nlohmann_json::nlohmann_json LibXml2::LibXml2 roost_options)
  # MPI is optional: without it roost-train runs on local threads only (and says so under mpirun).
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    target_link_libraries(roost_train PRIVATE MPI::MPI_CXX)
    target_compile_definitions(roost_train PRIVATE ROOST_HAVE_MPI=1)
    set(ROOST_MPIEXEC "${MPIEXEC_EXECUTABLE}" CACHE INTERNAL "mpirun for the trainer's integration test")
  else()
    message(STATUS "roost-train: MPI not found, building without it (apt-get install libopenmpi-dev openmpi-bin)")
    set(ROOST_MPIEXEC "" CACHE INTERNAL "mpirun for the trainer's integration test")
  endif()
  add_executable(roost-train ${CMAKE_CURRENT_SOURCE_DIR}/train/main.cpp)
  target_link_libraries(roost-train PRIVATE roost_train CLI11::CLI11 fmt::fmt roost_options)
endif()

add_executable(roost-localization-report ${CMAKE_CURRENT_SOURCE_DIR}/measure/localization_report.cpp)
target_link_libraries(roost-localization-report PRIVATE nlohmann_json::nlohmann_json roost_options)
add_executable(roost-localization-course ${CMAKE_CURRENT_SOURCE_DIR}/measure/localization_course.cpp)
target_link_libraries(roost-localization-course PRIVATE roost_net CLI11::CLI11 roost_options)
add_executable(roost-ball-drag-fit ${CMAKE_CURRENT_SOURCE_DIR}/measure/ball_drag_fit.cpp)
target_link_libraries(roost-ball-drag-fit PRIVATE roost_world nlohmann_json::nlohmann_json roost_options)

# roost-view: the match viewer (tools/view/). The page template in tools/view/page/ is embedded at build time.
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/src/*.cpp)
if(view_sources)
  set(view_page ${CMAKE_CURRENT_SOURCE_DIR}/view/page)
  set(view_header ${CMAKE_CURRENT_BINARY_DIR}/view/view_page_template.hpp)
  add_custom_command(
    OUTPUT ${view_header}
    COMMAND ${CMAKE_COMMAND} -DOUT=${view_header} -DHTML=${view_page}/view.html -DCSS=${view_page}/view.css
            -DJS=${view_page}/view.js -P ${CMAKE_CURRENT_SOURCE_DIR}/view/embed.cmake
    DEPENDS ${view_page}/view.html ${view_page}/view.css ${view_page}/view.js
            ${CMAKE_CURRENT_SOURCE_DIR}/view/embed.cmake
    COMMENT "Embedding the viewer page")
  add_library(roost_view STATIC ${view_sources} ${view_header})
  target_include_directories(roost_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/view/include
                                        PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/view)
  target_link_libraries(roost_view PUBLIC nlohmann_json::nlohmann_json PRIVATE roost_options)
  add_executable(roost-view ${CMAKE_CURRENT_SOURCE_DIR}/view/main.cpp)
  target_link_libraries(roost-view PRIVATE roost_view CLI11::CLI11 roost_options)
endif()
