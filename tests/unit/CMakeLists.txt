# One suite per library: tests/unit/<lib>/*_test.cpp -> test_<lib>, label "unit".
foreach(lib astro io maneuver entry pipeline store catalog_store bus)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
