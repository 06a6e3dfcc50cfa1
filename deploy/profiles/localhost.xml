<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack default Fast DDS profile: this machine only.
  - UDP limited to the loopback interface (interface whitelist 127.0.0.1), so no discovery
    multicast leaves the host; shared memory for data between local processes.
  - Discovery through unicast initial peers on 127.0.0.1 (loopback multicast is not reliable),
    announcing every 0.5 s so processes started together match in milliseconds and a late
    joiner within about a second.
  Loaded through DomainParticipantFactory::load_XML_profiles_file and applied as the factory's
  default participant QoS (is_default_profile) — selected by default, or by
  `dds_profile:=FILE` / `--dds-profile FILE`, or FASTRTPS_DEFAULT_PROFILES_FILE.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>curvetrack_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>curvetrack_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- initial peers reach participant indices 0..63 on this host -->
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="curvetrack_localhost" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_shm</transport_id>
          <transport_id>curvetrack_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>5</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period>
                <nanosec>100000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
