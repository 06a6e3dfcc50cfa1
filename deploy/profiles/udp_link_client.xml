<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack services on the ground/vehicle link with the Fast DDS Discovery Server of
  deploy/launch/split_flight_discovery_server.yaml: the CLIENT role of server id 0 at
  10.231.0.1:11811 (the ground end of the link), transports as udp_link.xml. Tools that must see
  every topic (the recorder, curvetrack-topic) use udp_link_super_client.xml instead: a plain
  client hears only of the topics it has endpoints on (docs/deployment.md, "Discovery Server").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>curvetrack_udp_link</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>10.231.0.1</address>
          <address>10.231.0.2</address>
          <!-- Loopback too: Fast DDS sends to a locator of its own host (the server, from a ground
               service) through 127.0.0.1; without it here that traffic was dropped and no
               participant on the ground found the server (udp_link.xml's multicast discovery
               does not need it). -->
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="curvetrack_udp_link_client" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_udp_link</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>10.231.0.1</address>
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
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
