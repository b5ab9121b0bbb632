<?xml version="1.0" encoding="UTF-8"?>
<!--
  DDS participant profiles of the project (Fast DDS 2.9 XML). Every participant is created from
  one of these by name (default: localhost) and refuses to start if this file or the profile
  cannot be loaded. See docs/dds.md.

  localhost        UDPv4 on 127.0.0.1 only, unicast discovery, no multicast, no SHM.
                   The default. Safe for ROS 2 Jazzy interop (SHM between Fast DDS 2.9 and 2.14 is
                   untested, docs/platform_notes.md), and leaves nothing in /dev/shm when a process is killed.
  localhost_shm    As localhost, plus the shared-memory transport (same latency here, docs/platform_notes.md).
  lan              Builtin transports on every interface, SPDP multicast discovery. Only when the
                   user picks it, for a real multi-machine lab.
  discovery_client Client of a Fast DDS Discovery Server at 127.0.0.1:11811 (server id 0),
                   no multicast. Start it as a backup server (its state kept in a file):
                   fastdds discovery -i 0 -l ADDR -p 11811 -b. Edit the address.
  static_peers     Several machines without any multicast: UDPv4 on every interface, discovery by
                   unicast to a fixed list of hosts. Edit initialPeersList: one locator per machine
                   of the deployment (docs/deployment.md); the same file on every machine.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Unicast discovery probes this many participants per host (default 4: docs/platform_notes.md, trap 3). -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>udp_any</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <non_blocking_send>true</non_blocking_send>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="localhost">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <!-- 0.5 s announcements: worst-case discovery about 0.6 s instead of 2.6 s (trap 4). -->
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="localhost_shm">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="lan">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>udp_any</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="discovery_client">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <!-- GUID prefix of server id 0, as `fastdds discovery -i 0` uses. Run it as a backup
                   server (-b): a restarted server restores its state from its file, so no
                   participant starves after a restart. -->
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <clientAnnouncementPeriod><sec>0</sec><nanosec>100000000</nanosec></clientAnnouncementPeriod>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4/></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
        <userTransports>
          <transport_id>udp_any</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
    <participant profile_name="static_peers">
      <rtps>
        <builtin>
          <discovery_config>
            <!-- Every participant announces itself to every port of every host in the list: at
                 0.5 s that flooded the links from 4 UAVs on (44 participants: 11 MB/s on the
                 ground station's link). A new participant announces itself 5 times 0.1 s apart,
                 then every 3 s; the lease outlives a 3 s outage plus an announcement period. -->
            <initialAnnouncements><count>5</count><period><sec>0</sec><nanosec>100000000</nanosec></period></initialAnnouncements>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Listening for discovery on unicast only (every interface): no multicast at all. -->
          <metatrafficUnicastLocatorList>
            <locator><udpv4/></locator>
          </metatrafficUnicastLocatorList>
          <!-- The machines of the deployment: edit these (ground station, operator station, drone link). -->
          <initialPeersList>
            <locator><udpv4><address>192.168.10.1</address></udpv4></locator>
            <locator><udpv4><address>192.168.10.2</address></udpv4></locator>
            <locator><udpv4><address>192.168.10.3</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <userTransports>
          <transport_id>udp_any</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
