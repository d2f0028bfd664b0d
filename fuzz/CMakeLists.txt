# Fuzz harnesses: every fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and has a seed corpus in
# fuzz/corpus/fuzz_<name>/. Adding a harness is adding that one file (and its seeds).
#  - GRIDNAV_LIBFUZZER=ON (clang): libFuzzer binaries (`make fuzz` runs them for a bounded time).
#  - otherwise: the same harnesses linked with replay_main.cpp, and a ctest test replays the corpus
#    (so `make check` runs every seed under ASan + UBSan).
file(GLOB GRIDNAV_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${GRIDNAV_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(GRIDNAV_LIBFUZZER)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()
  target_link_libraries(${name} PRIVATE gridnav_core)
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${_corpus})
    add_test(NAME ${name}_corpus COMMAND ${name} ${_corpus})
  endif()
endforeach()
