<?xml version="1.0" encoding="UTF-8" ?>
<!--
  deploy/profiles/localhost.xml for many participants on this machine (N vehicles in realtime,
  tests/bench/fleet/bench_fleet_realtime.py; docs/performance.md, "N vehicles in real time"):
  the same transports and initial peers, with Fast DDS' default announcement period (3 s) and
  lease (20 s) instead of 0.5 s and 5 s. Every participant sends its announcement to the 64
  initial-peer ports and to every participant it knows, and handles everyone else's: at 0.5 s
  that costs each participant about 1 % of a core with 40 participants on the machine, growing
  with their number (3N + 3 processes fly N vehicles). Processes started together still match at
  once (initial announcements, and a new participant is answered directly); a participant that
  dies without saying so is dropped after 20 s instead of 5 s.
  Select it with `dds_profile:=FILE` / `--dds-profile FILE`, or FASTRTPS_DEFAULT_PROFILES_FILE.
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

    <participant profile_name="curvetrack_localhost_fleet" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_shm</transport_id>
          <transport_id>curvetrack_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>20</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>3</sec>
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
