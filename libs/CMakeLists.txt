# Dependencies point one way (DESIGN.md): astro <- io, maneuver, entry <- pipeline <- services,
# tools; store and bus stand beside them; catalog_store joins pipeline and store for the two.
foreach(lib astro io maneuver entry pipeline store catalog_store bus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
