<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on loopback only, unicast discovery, no multicast: the counterpart of our
     "localhost" Fast DDS profile (a ROS 2 user would set the same in CYCLONEDDS_URI). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces><NetworkInterface address="127.0.0.1"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
