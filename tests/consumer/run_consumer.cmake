# ctest driver (cmake -P): runs the README's install-and-consume commands as written (the sh block after the
# "consumer-commands" marker of README.md), in a scratch folder where build/cpp is this build tree and tests/ the
# source's, so `cmake --install build/cpp ...` installs what was just built. Fails on any step.
set(work ${GRIDNAV_BUILD_DIR}/consumer/readme)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/build)
file(CREATE_LINK ${GRIDNAV_BUILD_DIR} ${work}/build/cpp SYMBOLIC)
file(CREATE_LINK ${GRIDNAV_SOURCE_DIR}/tests ${work}/tests SYMBOLIC)
file(READ ${GRIDNAV_SOURCE_DIR}/README.md readme)
string(FIND "${readme}" "<!-- consumer-commands" at)
if(at EQUAL -1)
  message(FATAL_ERROR "consumer: README.md has no consumer-commands block")
endif()
string(SUBSTRING "${readme}" ${at} -1 rest)
string(REGEX MATCH "```sh\n([^`]*)```" block "${rest}")
set(commands "${CMAKE_MATCH_1}")
if(commands STREQUAL "")
  message(FATAL_ERROR "consumer: empty consumer-commands block in README.md")
endif()
message(STATUS "consumer: running the README's commands:\n${commands}")
# The commands are run as written; only the environment says which cmake, compiler and generator (the ones this
# build uses), and under the sanitizers the link flags the instrumented library needs.
get_filename_component(cmake_dir ${CMAKE_COMMAND} DIRECTORY)
set(path "${cmake_dir}")
if(CONSUMER_MAKE_PROGRAM)
  get_filename_component(make_dir ${CONSUMER_MAKE_PROGRAM} DIRECTORY)
  set(path "${path}:${make_dir}")
endif()
set(env "PATH=${path}:$ENV{PATH}" "CXX=${CONSUMER_CXX_COMPILER}" "CMAKE_GENERATOR=${CONSUMER_GENERATOR}"
    "CMAKE_BUILD_TYPE=${CONSUMER_BUILD_TYPE}")
if(CONSUMER_SANITIZE)
  list(APPEND env "LDFLAGS=-fsanitize=address,undefined")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} sh -e -x -c "${commands}" WORKING_DIRECTORY ${work}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer: the README's commands failed (${rc})")
endif()
