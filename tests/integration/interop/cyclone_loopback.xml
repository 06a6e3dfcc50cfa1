<?xml version="1.0" encoding="UTF-8" ?>
<!-- Cyclone DDS for tests/integration/interop/test_cyclone.cpp: loopback only, unicast discovery
     on 127.0.0.1 (as deploy/profiles/localhost.xml does for Fast DDS). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
