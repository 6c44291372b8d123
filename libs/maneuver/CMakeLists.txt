# libs/maneuver: jump detection, analytic first guesses (seed 001), Ceres refinement, model choice.
argus_add_library(maneuver PUBLIC_DEPS argus::astro PRIVATE_DEPS fmt::fmt)
