<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack tools (curvetrack-topic, the recorder) on a Fast DDS Discovery Server network:
  the SUPER_CLIENT role, which receives every participant's and endpoint's discovery data from
  the server. A plain CLIENT (what ROS_DISCOVERY_SERVER makes of a participant) hears only of the
  topics it has endpoints on, so `curvetrack-topic echo` would never learn a topic's publishers
  and their QoS (docs/deployment.md, "Discovery Server").
  The server: fast-discovery-server -i 0 -l 127.0.0.1 -p 11811 (server id 0 has the GUID prefix
  below). Another address or port: edit the locator. Transports as localhost.xml.
  Use: give this file as the dds-profile of the tool (command line or FASTRTPS_DEFAULT_PROFILES_FILE).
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
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="curvetrack_discovery_super_client" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_shm</transport_id>
          <transport_id>curvetrack_loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration>
              <sec>5</sec>
            </leaseDuration>
          </discovery_config>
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
