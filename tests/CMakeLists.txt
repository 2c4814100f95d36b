include(GoogleTest)

# One test binary per mirrored source folder: tests/<module>/*_test.cc links
# only tpfit_<module> (and what it depends on), so a layer's tests build alone.
# tests/apps holds end-to-end tests of the tpfit executable.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(module ${dir} NAME)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*_test.cc)
  if(NOT TPFIT_WITH_OCC)
    # Without OpenCASCADE (-DTPFIT_WITH_OCC=OFF, e.g. the tsan preset) the
    # tests that use an OCC fitter (its header or an "occ-..." name) are
    # left out.
    foreach(src ${srcs})
      file(STRINGS ${src} occ_use REGEX "#include \"solvers/occ/|\"occ-")
      if(occ_use)
        list(REMOVE_ITEM srcs ${src})
      endif()
    endforeach()
  endif()
  if(NOT srcs)
    continue()
  endif()
  file(GLOB support CONFIGURE_DEPENDS ${dir}/*_support.cc ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cc)
  set(target tpfit_${module}_tests)
  add_executable(${target} ${srcs} ${support})
  if(TARGET tpfit_${module})
    target_link_libraries(${target} PRIVATE tpfit_${module})
  else()
    target_link_libraries(${target} PRIVATE tpfit)
  endif()
  target_link_libraries(${target} PRIVATE GTest::gtest_main GTest::gmock)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${target} PRIVATE
    TPFIT_DATA_DIR="${TPFIT_DATA_DIR}"
    TPFIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    TPFIT_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments"
    TPFIT_SCRIPTS_DIR="${TPFIT_SCRIPTS_DIR}"
    TPFIT_BINARY="$<TARGET_FILE:tpfit_cli>")
  if(module STREQUAL "apps")
    add_dependencies(${target} tpfit_cli)
    # The end-to-end fit test reads rs274 output with the io tests' parser.
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io/rs274_canon_support.cc)
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)
endforeach()
