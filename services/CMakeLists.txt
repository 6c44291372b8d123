add_subdirectory(argusd)
