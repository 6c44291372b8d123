<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS profile for tests, CI and the demo (see shared DDS-NOTES.md):
     unicast discovery on 127.0.0.1, no multicast. ParticipantIndex must be "auto" when multicast
     is off; each test uses its own domain id because unicast discovery serves a bounded number of
     participants per domain per host. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
