# NAO V6: Intel Atom E3845 (Silvermont), x86-64. The host's compiler tuned for the
# robot's processor, linked statically so that the robot's C library does not matter.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(CMAKE_C_COMPILER x86_64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER x86_64-linux-gnu-g++)
set(CMAKE_C_FLAGS_INIT "-march=silvermont -mtune=silvermont")
set(CMAKE_CXX_FLAGS_INIT "-march=silvermont -mtune=silvermont")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
set(TESSERA_HEADER_ONLY_DEPENDENCIES ON CACHE BOOL "" FORCE)
set(TESSERA_ROBOT_ONLY ON CACHE BOOL "" FORCE)
