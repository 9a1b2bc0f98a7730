# Project-wide compile options: warnings as errors, optional sanitizers.
add_library(icesim_options INTERFACE)
target_compile_options(icesim_options INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wno-unknown-pragmas)
if(ICESIM_SANITIZE)
  target_compile_options(icesim_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow analysis reports false maybe-uninitialized warnings inside the standard
    # library when sanitizer instrumentation is on; they stay warnings, not errors, there only.
    # (Clang has no such option and refuses it.)
    target_compile_options(icesim_options INTERFACE -Wno-error=maybe-uninitialized)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # At -O1 with the instrumentation clang cannot honour the vectorisation hints of the state
    # vector loops (core/fast_nvector.cpp) and says so; the optimised build honours them.
    target_compile_options(icesim_options INTERFACE -Wno-pass-failed)
  endif()
  target_link_options(icesim_options INTERFACE -fsanitize=address,undefined)
endif()

# icesim_add_module(NAME SOURCES... DEPENDS ...): one library target per module.
function(icesim_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_SOURCES)
    add_library(icesim_${name} STATIC ${ARG_SOURCES})
    target_include_directories(icesim_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(icesim_${name} PUBLIC icesim_options ${ARG_DEPENDS})
  else()
    # A module without sources yet is header-only.
    add_library(icesim_${name} INTERFACE)
    target_include_directories(icesim_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(icesim_${name} INTERFACE icesim_options ${ARG_DEPENDS})
  endif()
endfunction()
