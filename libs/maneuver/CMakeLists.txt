# libs/maneuver: jump detection, analytic first guesses (seed 001), Ceres refinement, model choice.
# argus::io is public for the report records (io::Burn, io::ModelAlternative) that model_choice.hpp
# produces; io depends only on astro, so there is no cycle.
argus_add_library(maneuver PUBLIC_DEPS argus::astro argus::io PRIVATE_DEPS fmt::fmt Ceres::ceres glog::glog)
