<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack Fast DDS profile: this machine only, UDP on loopback WITHOUT shared memory.
  For tests that SIGKILL processes: Fast DDS 2.9's SHM transport can leave the peers of a killed
  process waiting on its interprocess mutexes ("owner died"); UDP has no such shared state.
  Otherwise identical to localhost.xml.
  - UDP limited to the loopback interface (interface whitelist 127.0.0.1): nothing leaves the host.
  - Discovery through unicast initial peers on 127.0.0.1, announcing every 0.5 s.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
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

    <participant profile_name="curvetrack_localhost_udp" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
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
