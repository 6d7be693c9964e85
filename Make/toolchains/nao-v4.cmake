# NAO V4/V5: Intel Atom Z530, 32-bit. Debian's i686 cross compiler, linked statically so
# that the robot's older C library does not matter.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR i686)
set(CMAKE_C_COMPILER i686-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER i686-linux-gnu-g++)
# SSE arithmetic, not x87: the same rounding as the host build, so outputs compare closely.
set(CMAKE_C_FLAGS_INIT "-march=atom -mtune=atom -mfpmath=sse")
set(CMAKE_CXX_FLAGS_INIT "-march=atom -mtune=atom -mfpmath=sse")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
set(CMAKE_FIND_ROOT_PATH /usr/i686-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Eigen and nlohmann-json are headers only; see TESSERA_HEADER_ONLY_DEPENDENCIES.
set(TESSERA_HEADER_ONLY_DEPENDENCIES ON CACHE BOOL "" FORCE)
set(TESSERA_ROBOT_ONLY ON CACHE BOOL "" FORCE)
