# The embedded default scene: configs/default.yaml compiled into the executable.
file(READ "${PROJECT_SOURCE_DIR}/configs/default.yaml" FLOES_DEFAULT_SCENE)
configure_file(default_scene.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/driver/default_scene.hpp" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/default.yaml")

floes_add_module(driver
  SOURCES run_loop.cpp output.cpp data_models.cpp restart_schedule.cpp
  DEPS floes_model floes_io floes_core)
target_include_directories(floes_driver PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")

add_executable(floes main.cpp)
target_link_libraries(floes PRIVATE floes_driver CLI11::CLI11)
