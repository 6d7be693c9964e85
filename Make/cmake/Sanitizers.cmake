# Sanitizers: -DTESSERA_SANITIZE=address,undefined builds everything (libraries, apps, tests)
# with AddressSanitizer and UndefinedBehaviorSanitizer; Make/sanitize.sh makes such a build in
# Build/Asan and runs the tests in it. A UBSan finding stops the program (no recovery), so a
# test cannot pass over one. The frame pointer is kept for ASan's fast stack traces.
set(TESSERA_SANITIZE "" CACHE STRING "Comma-separated sanitizers to build with (e.g. address,undefined)")
if(TESSERA_SANITIZE)
  string(REPLACE "," ";" tessera_sanitizers "${TESSERA_SANITIZE}")
  foreach(sanitizer IN LISTS tessera_sanitizers)
    if(NOT sanitizer MATCHES "^(address|undefined|leak)$")
      message(FATAL_ERROR "TESSERA_SANITIZE: unknown sanitizer '${sanitizer}' (address, undefined or leak)")
    endif()
  endforeach()
  add_compile_options(-fsanitize=${TESSERA_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TESSERA_SANITIZE})
endif()
