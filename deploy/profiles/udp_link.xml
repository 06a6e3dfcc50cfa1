<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack Fast DDS profile for the ground/vehicle split (deploy/launch/split_flight.yaml,
  split_flight_discovery_server.yaml): UDPv4 only on the link between the two hosts, no shared
  memory, standard multicast discovery (239.255.0.1) on that link, announcing every second.
  The whitelist holds both ends of the link: each host has one of them, so its participants use
  the link and nothing else (not loopback, not another network). On real machines write the two
  addresses of your link here (docs/deployment.md).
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
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="curvetrack_udp_link" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_udp_link</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>5</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>1</sec>
            </leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
