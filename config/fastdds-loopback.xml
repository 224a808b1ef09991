<?xml version="1.0" encoding="UTF-8" ?>
<!-- A Fast DDS (eProsima, 2.x) profile for talking to Vision Graph on this machine, the
     counterpart of cyclonedds-loopback.xml: one UDPv4 transport restricted to 127.0.0.1 (the
     built-in UDP and shared-memory transports off), no multicast, discovery by unicast to the
     participant ports on 127.0.0.1, and a participant lease of 1.5 s announced every 0.5 s so
     that the project's processes notice a vanished Fast DDS participant within 2 s.
     Use: FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/config/fastdds-loopback.xml (the participant
     profile is the default one), or load it and name the profile "vg_loopback". -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vg_loopback_udpv4</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <!-- Initial peers without a port stand for the participant ports 0..N on 127.0.0.1;
             Cyclone's ParticipantIndex goes up to 64 in cyclonedds-loopback.xml. -->
        <maxInitialPeersRange>65</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="vg_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>vg_loopback_udpv4</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>1</sec>
              <nanosec>500000000</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
