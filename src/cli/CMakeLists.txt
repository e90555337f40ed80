file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(star-rt ${cli_srcs})
target_link_libraries(star-rt PRIVATE star_tools star_run star_agent star_screen star_games CLI11::CLI11 Threads::Threads)
set_target_properties(star-rt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
