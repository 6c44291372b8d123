# Generated DDS types: idlc turns argus.idl into C at build time (nothing generated is committed).
#
# idlc_generate makes an INTERFACE target whose INTERFACE_SOURCES (argus.c, argus.h) are compiled
# into every target that links it (DDS-NOTES.md). So exactly one target links it: the static
# library argus_proto, which compiles argus.c once, links CycloneDDS::ddsc, and re-exports the
# directory holding the generated argus.h. Everything else links argus::proto.
#
# CycloneDDSConfig.cmake already includes idlc/Generate.cmake; Debian packages no
# CycloneDDS::idlc target, so Generate.cmake looks for `idlc` on PATH (cyclonedds-tools).
if(NOT COMMAND idlc_generate)
  message(FATAL_ERROR "idlc_generate() not found: CycloneDDS's CMake config did not load it")
endif()
# The structs are @final explicitly, so idlc's warning about its implicit default is noise.
idlc_generate(TARGET argus_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/argus.idl
              WARNINGS no-implicit-extensibility)
add_library(argus_proto STATIC ${CMAKE_CURRENT_SOURCE_DIR}/proto_anchor.c)
add_library(argus::proto ALIAS argus_proto)
target_link_libraries(argus_proto PUBLIC CycloneDDS::ddsc PRIVATE argus_idl_gen)
# Same directory idlc_generate writes to (its -o is CMAKE_CURRENT_BINARY_DIR of this file).
target_include_directories(argus_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
# Consumers include argus.h: make sure it exists before any of them compiles.
add_dependencies(argus_proto argus_idl_gen_generate)
