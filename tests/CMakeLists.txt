# Tests: unit/<lib> (one GoogleTest suite per library, label "unit"), integration/ (real argusd
# over real DDS on loopback, label "integration"), interop/ (the real argusd with a Fast DDS
# peer, label "integration"), validation/ (published tables, label "validation"), e2e/ (argusd's
# dashboard in headless Chromium, label "e2e"), fuzz/ (libFuzzer targets, built by the `fuzz`
# preset).
if(ARGUS_BUILD_TESTS)
  foreach(dir unit integration interop validation e2e)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(ARGUS_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
