<?xml version="1.0" encoding="UTF-8" ?>
<!--
  curvetrack Fast DDS profile for several hosts: UDPv4 only (no shared memory, so processes in
  network namespaces or on other machines never try SHM), every interface, standard multicast
  discovery on 239.255.0.1, announcing every second.
  Use only on a network of your own (or the test's network namespaces): discovery multicast
  goes out of every interface.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>curvetrack_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="curvetrack_udp" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>curvetrack_udp</transport_id>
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
