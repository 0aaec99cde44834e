<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only eProsima Fast DDS 2.x profile, the counterpart of loopback.xml for tools
     built on Fast DDS (tools/fastdds_monitor; README "Watching a run"). One UDPv4 transport
     whitelisted to 127.0.0.1, the builtin transports (UDP on every interface, shared memory)
     off, discovery by unicast to 127.0.0.1 only (no multicast locator at all), and the same
     3 s participant lease as loopback.xml. Participant ids up to 100 are tried as peers, as
     loopback.xml's MaxAutoParticipantIndex, so Cyclone participants of a busy domain are
     found whatever their index.
       FASTRTPS_DEFAULT_PROFILES_FILE=configs/dds/fastdds_loopback.xml <Fast DDS program>
     or load it and create the participant with profile "cgnp_loopback". -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>cgnp_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>100</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="cgnp_loopback" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>cgnp_udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <!-- Multicast off: builtin endpoints avoid multicast, no multicast locator is
               listed, and Fast DDS 2.9 adds none once unicast locators are given (it rejects
               an empty list). Measured (cgnp-fastdds-monitor under strace, in a network
               namespace of its own, 6 s): it joins no multicast group (no IP_ADD_MEMBERSHIP)
               and sends all 1103 datagrams to 127.0.0.1; its send socket only gets Fast DDS's
               IP_MULTICAST_IF 127.0.0.1 and TTL 1, and nothing is sent to a 224/4 address. -->
          <avoid_builtin_multicast>true</avoid_builtin_multicast>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
