# libs/entry: atmospheric entry (seed 000): the 3-DOF numerical reference, the analytic
# piecewise-constant method, entry atmospheres, de-orbit and skip scenarios, reentry predictions.
argus_add_library(entry PUBLIC_DEPS argus::astro nlohmann_json::nlohmann_json)
