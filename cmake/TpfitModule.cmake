# tpfit_module(NAME [DIR dir] [EXCLUDE subdir...] DEPS targets...
#              [SYSTEM_INCLUDES dirs...] [DEFINES defs...])
# One static library per top-level folder, its sources globbed so that adding a
# file needs no edit here. Headers are included as "folder/file.h" from the
# source root. A folder without .cc files becomes an INTERFACE library.
set(TPFIT_MODULE_TARGETS "" CACHE INTERNAL "")

function(tpfit_module name)
  cmake_parse_arguments(M "" "DIR" "EXCLUDE;DEPS;SYSTEM_INCLUDES;DEFINES" ${ARGN})
  if(NOT M_DIR)
    set(M_DIR ${name})
  endif()
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${M_DIR}/*.cc)
  file(GLOB_RECURSE hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${M_DIR}/*.h)
  foreach(ex ${M_EXCLUDE})
    list(FILTER srcs EXCLUDE REGEX "/${M_DIR}/${ex}/")
    list(FILTER hdrs EXCLUDE REGEX "/${M_DIR}/${ex}/")
  endforeach()
  set(target tpfit_${name})
  if(srcs)
    add_library(${target} STATIC ${srcs})
    target_link_libraries(${target} PUBLIC ${M_DEPS})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tpfit>)
    target_include_directories(${target} SYSTEM PUBLIC ${M_SYSTEM_INCLUDES})
    target_compile_definitions(${target} PUBLIC ${M_DEFINES})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                               EXPORT_NAME ${name})
  else()
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${M_DEPS})
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tpfit>)
    target_include_directories(${target} SYSTEM INTERFACE ${M_SYSTEM_INCLUDES})
    target_compile_definitions(${target} INTERFACE ${M_DEFINES})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  endif()
  install(FILES ${hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tpfit/${M_DIR})
  set(TPFIT_MODULE_TARGETS ${TPFIT_MODULE_TARGETS} ${target} CACHE INTERNAL "")
endfunction()
