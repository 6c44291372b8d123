# libs/pipeline: the catalog pipeline shared by argusd and `argus detect`.
argus_add_library(pipeline PUBLIC_DEPS argus::io argus::maneuver Threads::Threads PRIVATE_DEPS argus::entry fmt::fmt yaml-cpp)
