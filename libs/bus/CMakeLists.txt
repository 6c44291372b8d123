# libs/bus: a thin RAII layer over the Cyclone DDS C API, QoS profiles, record <-> IDL conversion.
argus_add_library(bus PUBLIC_DEPS argus::io argus::proto CycloneDDS::ddsc)
