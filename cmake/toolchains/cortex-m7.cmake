# Bare-metal Cortex-M7 (hard float, double-precision FPU) with Debian's gcc-arm-none-eabi and newlib
# (nano specs). Only static libraries are needed for gridnav::core; examples link with nosys stubs so
# their size can be measured (they are not run).
#   cmake -S . -B build/cortex-m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake \
#         -DGRIDNAV_CORE_ONLY=ON -DGRIDNAV_BUILD_TESTS=OFF
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(_gridnav_m7 "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard --specs=nano.specs -ffunction-sections -fdata-sections -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${_gridnav_m7}")
set(CMAKE_CXX_FLAGS_INIT "${_gridnav_m7} -fno-exceptions -fno-rtti")
# nano printf drops %f unless _printf_float is linked in (the example prints costs with %.3f).
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nosys.specs -Wl,--gc-sections -u _printf_float")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# No position-independent code on bare metal.
set(CMAKE_POSITION_INDEPENDENT_CODE OFF CACHE BOOL "" FORCE)
