# libs/io: TLE, CCSDS OPM/OMM/OEM, and the JSON Lines state/report codecs.
argus_add_library(io PUBLIC_DEPS argus::astro nlohmann_json::nlohmann_json
                     PRIVATE_DEPS PkgConfig::TINYXML2)
