# The `tpfit` command: one file a verb (cmd_*.cc), each registering itself
# with the verb table in command_registry.h.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(tpfit_cli ${app_srcs})
set_target_properties(tpfit_cli PROPERTIES OUTPUT_NAME tpfit)
target_link_libraries(tpfit_cli PRIVATE tpfit gflags)
target_compile_definitions(tpfit_cli PRIVATE
  TPFIT_SCRIPTS_DIR="${TPFIT_SCRIPTS_DIR}"
  TPFIT_VERSION="${PROJECT_VERSION}")
install(TARGETS tpfit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
