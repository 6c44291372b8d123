<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS profile for running Argus on a network (the systemd unit reads it as
     /etc/argus/cyclonedds.xml; tests and the demo use cyclonedds-loopback.xml instead).
     CYCLONEDDS_URI="file:///etc/argus/cyclonedds.xml[,file:///etc/argus/security.xml]".

     What Cyclone 0.10 takes from XML is the transport: interfaces, discovery, sizes, tracing,
     security. The QoS of Argus's topics are not XML profiles (Cyclone 0.10 has none); they are
     fixed in code, libs/bus/include/argus/bus/qos.hpp, so that every Argus program agrees:

       argus_OrbitState, argus_ElementSet   RELIABLE. Argus's producers: KEEP_ALL (an
                                            unacknowledged OD is never overwritten; a lagging
                                            reader blocks the write), write batching in argus
                                            replay, TRANSIENT_LOCAL with a keep-last
                                            durability service (64 per object; argus replay's
                                            durable-depth option, 4) so a restarted daemon
                                            gets what it missed (foreign producers may be
                                            KEEP_LAST: history is not matched); AUTOMATIC
                                            liveliness, autodispose off. argusd's readers:
                                            KEEP_ALL up to 16384 samples; at the bound they
                                            refuse samples and the reliable producer sends them
                                            again (back-pressure, nothing lost; a keep-last
                                            reader would overwrite unread ODs uncounted).
                                            /metrics counts refusals and real losses.
       argus_ManeuverReport                 RELIABLE, KEEP_LAST 1 per report id (a re-issued
                                            report replaces the earlier version),
                                            TRANSIENT_LOCAL: a late subscriber gets the reports
                                            argusd holds; liveliness lease, so a dead daemon is
                                            visible to its subscribers
       argus_TrackEvent                     RELIABLE, KEEP_LAST 64 per object, VOLATILE
     Types are @final and travel as XCDR1, so Fast DDS 2.9 can read and write them
     (../shared/docs/DDS-NOTES.md; tests/interop runs argusd against a Fast DDS 2.9.1 peer). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <!-- The interface to talk on: "auto" picks the first usable one; name one (eth0) or an
           address on hosts with several. -->
      <Interfaces><NetworkInterface autodetermine="true"/></Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <!-- Large catalogs: report samples are a few kB; leave room below the IP MTU. -->
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Hosts reachable by unicast only (other subnets, clouds without multicast):
      <Peers><Peer address="od-producer.example.org"/></Peers> -->
    </Discovery>
    <Internal>
      <!-- Fast DDS disposes hit the right instance only with key hashes (DDS-NOTES.md). -->
      <GenerateKeyhash>true</GenerateKeyhash>
    </Internal>
    <Tracing>
      <!-- Cyclone's own log: warnings to stderr, which journald keeps with argusd's. -->
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
