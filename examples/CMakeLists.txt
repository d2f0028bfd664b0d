# C++ examples: every examples/<name>.cpp is one program linked with gridnav::core and run by ctest
# (under the emulator in cross builds).
file(GLOB GRIDNAV_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${GRIDNAV_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gridnav_core)
  if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")  # bare metal: built (size measured), not run
    add_test(NAME example_${name} COMMAND ${name})
  endif()
endforeach()
