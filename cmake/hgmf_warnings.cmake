# Compiler warnings for every hgmf target: hgmf_set_warnings(<target>).
function(hgmf_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(HGMF_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# hgmf_add_module(<name> SOURCES ... DEPENDS ...): the library target hgmf_<name>,
# with the include root src/ so that headers are included as "module/file.hpp".
function(hgmf_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_SOURCES)
    add_library(hgmf_${name} STATIC ${ARG_SOURCES})
    target_include_directories(hgmf_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(hgmf_${name} PUBLIC ${ARG_DEPENDS})
    hgmf_set_warnings(hgmf_${name})
  else()
    add_library(hgmf_${name} INTERFACE)
    target_include_directories(hgmf_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(hgmf_${name} INTERFACE ${ARG_DEPENDS})
  endif()
endfunction()
