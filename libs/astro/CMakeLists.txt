# libs/astro: time scales, frames, elements, force models, numerical propagator + STM, SGP4.
argus_add_library(astro PUBLIC_DEPS Eigen3::Eigen PRIVATE_DEPS PkgConfig::ERFA)
